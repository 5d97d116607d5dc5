#include "planner/graph_search.hpp"

#include <algorithm>
#include <limits>

#include "planner/inertializer.hpp"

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
  stray_.assign(n, 0.0f);
  stray_prefix_.assign(n + 1, 0.0);
  // Where the run of natural frames after a jump ends, for every possible jump destination.
  run_end_.resize(n);
  for (std::uint32_t f = 0; f < n; ++f) {
    std::uint32_t e = f;
    for (int i = 1; i < costs_.min_frames_after_jump; ++i) {
      auto next = db.next_frame(e);
      if (!next) break;
      e = *next;
    }
    run_end_[f] = e;
  }
  prepare_jump_costs();
}

namespace {

// A frame's local rotations and angular velocities (zero where no frame leads into it).
struct FrameMotion {
  std::vector<Eigen::Quaternionf> rotations;
  std::vector<Eigen::Vector3f> velocities;
};

void frame_motion(const motion::MotionDatabase& db, std::uint32_t f, std::vector<Eigen::Quaternionf>& scratch,
                  FrameMotion& out) {
  db.decode_rotations(f, out.rotations);
  bool led_into = f > 0 && db.next_frame(f - 1) == f;
  if (led_into) db.decode_rotations(f - 1, scratch);
  for (std::size_t j = 0; j < out.rotations.size(); ++j) {
    out.velocities[j].setZero();
    if (led_into) out.velocities[j] = quat_to_rotation_vector(out.rotations[j] * scratch[j].conjugate()) * db.fps();
  }
}

}  // namespace

// The fixed part of every transition's cost: duration-equivalent, joint distance, and how fast
// the blend would move the joints (the rotation and velocity mismatch at the jump).
void GraphSearch::prepare_jump_costs() {
  auto edges = db_->all_transitions();
  jump_cost_.assign(edges.size(), 0.0f);
  std::size_t n = static_cast<std::size_t>(db_->joint_count());
  FrameMotion a{std::vector<Eigen::Quaternionf>(n), std::vector<Eigen::Vector3f>(n)}, b = a;
  std::vector<Eigen::Quaternionf> scratch(n);
  const auto& end_site = db_->skeleton().is_end_site;
  for (std::uint32_t f = 0; f < db_->frame_count(); ++f) {
    auto out = db_->transitions(f);
    if (out.empty()) continue;
    frame_motion(*db_, f, scratch, a);
    for (std::size_t k = 0; k < out.size(); ++k) {
      frame_motion(*db_, out[k].to_frame, scratch, b);
      float speed = 0;
      for (std::size_t j = 0; j < n; ++j)
        if (!end_site[j])
          speed = std::max(speed, (a.velocities[j] - b.velocities[j]).norm() +
                                      costs_.offset_speed_per_rad *
                                          quat_to_rotation_vector(a.rotations[j] * b.rotations[j].conjugate()).norm());
      jump_cost_[db_->first_transition(f) + k] = costs_.jump_cost_s + costs_.jump_cost_per_m * out[k].distance_m +
                                                 costs_.jump_cost_per_rad_s * std::max(0.0f, speed - costs_.jump_free_speed_rad_s);
    }
  }
}

// The stray cost of every frame for this segment, and its running sum (a run's cost is then a
// difference of two sums: runs are consecutive frames).
void GraphSearch::prepare_stray(const BoardSegment* segment) {
  if (segment == nullptr && !stray_active_) return;
  stray_active_ = segment != nullptr;
  auto tips = db_->fingertip_board_m();
  for (std::size_t f = 0; f < stray_.size(); ++f) {
    stray_[f] = segment ? costs_.stray_weight_per_m * segment->distance(motion::to_eigen(tips[f])) * dt_s_ : 0.0f;
    stray_prefix_[f + 1] = stray_prefix_[f] + stray_[f];
  }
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

float GraphSearch::run_cost(std::uint32_t first, std::uint32_t last) const {
  return static_cast<float>(last - first + 1) * dt_s_ + static_cast<float>(stray_prefix_[last + 1] - stray_prefix_[first]);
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
void GraphSearch::relax_jump(std::uint32_t from, std::uint32_t transition, std::uint32_t goal) {
  std::uint32_t first = db_->all_transitions()[transition].to_frame;
  std::uint32_t last = (goal >= first && goal <= run_end_[first]) ? goal : run_end_[first];
  relax(from, last, jump_cost_[transition] + run_cost(first, last), first);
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
  prepare_stray(segment);
  ++search_id_;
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
    if (item.frame == to) {
      found = true;
      break;
    }
    if (auto next = db_->next_frame(item.frame)) relax(item.frame, *next, dt_s_ + stray_[*next], kNatural);
    std::uint32_t first = db_->first_transition(item.frame);
    std::uint32_t count = static_cast<std::uint32_t>(db_->transitions(item.frame).size());
    for (std::uint32_t k = 0; k < count; ++k) relax_jump(item.frame, first + k, to);
  }
  if (!found || !build_path(from, to, max_frames, path)) {
    path.clear();
    return false;
  }
  return true;
}

}  // namespace kiosk::planner
