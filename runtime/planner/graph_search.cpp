#include "planner/graph_search.hpp"

#include <algorithm>
#include <limits>

namespace kiosk::planner {
namespace {

// Min-heap order for std::push_heap / pop_heap.
bool heap_after(const auto& a, const auto& b) { return a.cost > b.cost; }

constexpr std::uint32_t kNatural = 0xffffffffu;

}  // namespace

GraphSearch::GraphSearch(const motion::MotionDatabase& db, SearchCosts costs)
    : db_(&db), costs_(costs), dt_s_(1.0f / db.fps()) {
  std::size_t n = db.frame_count();
  cost_.assign(n, 0.0f);
  parent_.assign(n, 0);
  via_.assign(n, kNatural);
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

void GraphSearch::relax(std::uint32_t from, std::uint32_t to, float edge_cost, std::uint32_t via) {
  float c = cost_[from] + edge_cost;
  if (stamp_[to] == search_id_ && cost_[to] <= c) return;
  stamp_[to] = search_id_;
  cost_[to] = c;
  parent_[to] = from;
  via_[to] = via;
  if (heap_.size() < heap_.capacity()) push({c, to});
}

// A jump to t.to_frame and the natural frames after it, as one edge to the run's last frame
// (or to the goal, when the run passes it).
void GraphSearch::relax_jump(std::uint32_t from, const motion::TransitionRecord& t, std::uint32_t goal,
                             const BoardSegment* segment) {
  std::uint32_t n = t.to_frame;
  float c = dt_s_ + costs_.jump_cost_s + costs_.jump_cost_per_m * t.distance_m + stray_cost(n, segment);
  for (int i = 1; i < costs_.min_frames_after_jump && n != goal; ++i) {
    auto next = db_->next_frame(n);
    if (!next) break;
    n = *next;
    c += dt_s_ + stray_cost(n, segment);
  }
  relax(from, n, c, t.to_frame);
}

bool GraphSearch::build_path(std::uint32_t from, std::uint32_t to, std::size_t max_frames,
                             std::vector<std::uint32_t>& path) const {
  for (std::uint32_t n = to;;) {
    // Frames n back to via_[n] are a jump's run (consecutive), else n alone was played.
    std::uint32_t first = via_[n] == kNatural ? n : via_[n];
    for (std::uint32_t f = n;; --f) {
      if (path.size() == max_frames) return false;
      path.push_back(f);
      if (f == first) break;
    }
    if (n == from && via_[n] == kNatural) break;
    n = parent_[n];
  }
  std::reverse(path.begin(), path.end());
  return true;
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
  via_[from] = kNatural;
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
    if (auto next = db_->next_frame(item.frame)) relax(item.frame, *next, dt_s_ + stray_cost(*next, segment), kNatural);
    for (const motion::TransitionRecord& t : db_->transitions(item.frame)) relax_jump(item.frame, t, to, segment);
  }
  if (!found || !build_path(from, to, max_frames, path)) {
    path.clear();
    return false;
  }
  return true;
}

}  // namespace kiosk::planner
