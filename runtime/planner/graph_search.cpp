#include "planner/graph_search.hpp"

#include <algorithm>
#include <limits>

namespace kiosk::planner {
namespace {

// Min-heap order for std::push_heap / pop_heap.
bool heap_after(const auto& a, const auto& b) { return a.cost > b.cost; }

}  // namespace

GraphSearch::GraphSearch(const motion::MotionDatabase& db, SearchCosts costs)
    : db_(&db), costs_(costs), dt_s_(1.0f / db.fps()) {
  std::size_t n = db.frame_count();
  cost_.assign(n, 0.0f);
  parent_.assign(n, 0);
  stamp_.assign(n, 0);
  heap_.reserve(n + db.all_transitions().size() + 1);
}

void GraphSearch::push(Item item) {
  heap_.push_back(item);
  std::push_heap(heap_.begin(), heap_.end(), heap_after<Item, Item>);
}

GraphSearch::Item GraphSearch::pop() {
  std::pop_heap(heap_.begin(), heap_.end(), heap_after<Item, Item>);
  Item top = heap_.back();
  heap_.pop_back();
  return top;
}

float GraphSearch::stray_cost(std::uint32_t frame, const BoardSegment* segment) const {
  if (segment == nullptr) return 0.0f;
  return costs_.stray_weight_per_m * segment->distance(motion::to_eigen(db_->fingertip_board_m()[frame])) * dt_s_;
}

void GraphSearch::relax(std::uint32_t from, std::uint32_t to, float edge_cost) {
  float c = cost_[from] + edge_cost;
  if (stamp_[to] == search_id_ && cost_[to] <= c) return;
  stamp_[to] = search_id_;
  cost_[to] = c;
  parent_[to] = from;
  if (heap_.size() < heap_.capacity()) push({c, to});
}

bool GraphSearch::search(std::uint32_t from, std::uint32_t to, const BoardSegment* segment, std::size_t max_frames,
                         std::vector<std::uint32_t>& path) {
  path.clear();
  if (from >= db_->frame_count() || to >= db_->frame_count()) return false;
  ++search_id_;
  expanded_ = 0;
  heap_.clear();
  stamp_[from] = search_id_;
  cost_[from] = 0.0f;
  parent_[from] = from;
  push({0.0f, from});
  bool found = false;
  while (!heap_.empty()) {
    Item item = pop();
    if (item.cost > cost_[item.frame]) continue;  // a stale entry
    ++expanded_;
    if (item.frame == to) {
      found = true;
      break;
    }
    if (auto next = db_->next_frame(item.frame)) relax(item.frame, *next, dt_s_ + stray_cost(*next, segment));
    for (const motion::TransitionRecord& t : db_->transitions(item.frame))
      relax(item.frame, t.to_frame,
            dt_s_ + costs_.jump_cost_s + costs_.jump_cost_per_m * t.distance_m + stray_cost(t.to_frame, segment));
  }
  if (!found) return false;
  for (std::uint32_t f = to;; f = parent_[f]) {
    if (path.size() == max_frames) {
      path.clear();
      return false;
    }
    path.push_back(f);
    if (f == from) break;
  }
  std::reverse(path.begin(), path.end());
  return true;
}

}  // namespace kiosk::planner
