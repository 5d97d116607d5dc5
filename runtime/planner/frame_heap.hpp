// A min-heap of (key, frame) for the graph search: four children per node (half the depth of a
// binary heap, and the four children share a cache line), a fixed capacity reserved once.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace kiosk::planner {

class FrameHeap {
 public:
  struct Item {
    float key;
    std::uint32_t frame;
  };

  void reserve(std::size_t capacity) { items_.reserve(capacity); }
  void clear() { items_.clear(); }
  bool empty() const { return items_.empty(); }
  std::size_t size() const { return items_.size(); }
  bool full() const { return items_.size() == items_.capacity(); }
  float top_key() const { return items_.front().key; }

  void push(Item item) {
    std::size_t i = items_.size();
    items_.push_back(item);
    while (i > 0) {
      std::size_t parent = (i - 1) / 4;
      if (items_[parent].key <= item.key) break;
      items_[i] = items_[parent];
      i = parent;
    }
    items_[i] = item;
  }

  Item pop() {
    Item top = items_.front();
    Item last = items_.back();
    items_.pop_back();
    if (!items_.empty()) sift_down(last);
    return top;
  }

 private:
  void sift_down(Item item) {
    std::size_t i = 0, n = items_.size();
    for (;;) {
      std::size_t first = 4 * i + 1;
      if (first >= n) break;
      std::size_t best = first;
      if (first + 3 < n) {
        // All four children: which is least is a coin toss to the branch predictor, so it is
        // worked out with arithmetic on the comparisons, not branches (ties to the lower child).
        const Item* c = &items_[first];
        std::size_t low = first + (c[1].key < c[0].key), high = first + 2 + (c[3].key < c[2].key);
        float low_key = std::min(c[0].key, c[1].key), high_key = std::min(c[2].key, c[3].key);
        best = low + (high - low) * static_cast<std::size_t>(high_key < low_key);
      } else {
        for (std::size_t c = first + 1; c < n; ++c)
          if (items_[c].key < items_[best].key) best = c;
      }
      if (item.key <= items_[best].key) break;
      items_[i] = items_[best];
      i = best;
    }
    items_[i] = item;
  }

  std::vector<Item> items_;
};

}  // namespace kiosk::planner
