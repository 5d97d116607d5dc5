// Lower bounds on a search's cost to its goal, for A* (ALT: A*, landmarks, triangle inequality;
// Goldberg & Harrelson 2005). A few frames are chosen as landmarks and the cheapest cost from
// each landmark to every frame, and from every frame to each landmark, is computed once. Then
// for any frames v and t and landmark L:
//   d(v, t) ≥ d(L, t) − d(L, v)   and   d(v, t) ≥ d(v, L) − d(t, L).
// The distances are those of a relaxed graph whose every path costs no more than the search's:
// playing a frame costs dt, a jump its fixed cost + dt, and a jump may be left at once (the
// search keeps min_frames_after_jump frames after it, and adds stray cost ≥ 0 during a trace).
// So the bound never exceeds the true cost, for approach and trace searches alike, and the
// search stays optimal while settling only frames that could lie on a cheaper path. (Bounds on
// the search's exact graph, with the runs after jumps, were tried: they were looser, since a
// goal may be reached mid-run and left only as if a jump had just landed there.)
#pragma once

#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include "motion/motion_database.hpp"

namespace kiosk::planner {

class LandmarkBounds {
 public:
  static constexpr int kLandmarks = 16;
  static constexpr int kActive = 8;  // landmarks used by one search: the best for its endpoints

  // jump_costs: the fixed cost of every transition (parallel to db.all_transitions()); count:
  // how many landmarks, at most kLandmarks (0: every bound is 0).
  LandmarkBounds(const motion::MotionDatabase& db, std::span<const float> jump_costs, float dt_s,
                 int count = kLandmarks);

  // Chooses the landmarks that bound the cost from `from` to `goal` best.
  void set_goal(std::uint32_t from, std::uint32_t goal);
  // Every bound 0 until the next set_goal(): for a search they would not help.
  void clear_goal() { in_use_ = false; }

  // A lower bound on the cost from `frame` (left freely) to the goal.
  float bound(std::uint32_t frame) const {
    if (!in_use_) return 0.0f;
    const float* from = row(frame);
    const float* to = from + kLandmarks;
    float b = 0.0f;
    for (int k = 0; k < kActive; ++k)
      b = std::max(b, std::max(goal_from_[k] - from[active_[k]], to[active_[k]] - goal_to_[k]));
    return b;
  }

  // For a search from both ends: half of (the bound to the goal − the bound from the start).
  // Its differences along an edge never exceed the edge's cost, either way, so both halves of
  // the search can use it as their A* bound (Ikeda et al.'s average potential).
  float potential(std::uint32_t frame) const {
    if (!in_use_) return 0.0f;
    const float* from = row(frame);
    const float* to = from + kLandmarks;
    float to_goal = 0.0f, from_start = 0.0f;
    for (int k = 0; k < kActive; ++k) {
      float f = from[active_[k]], t = to[active_[k]];
      to_goal = std::max(to_goal, std::max(goal_from_[k] - f, t - goal_to_[k]));
      from_start = std::max(from_start, std::max(f - start_from_[k], start_to_[k] - t));
    }
    return 0.5f * (to_goal - from_start);
  }

  // Asks for a frame's distances ahead of bound() or potential() (two cache lines).
  void prefetch(std::uint32_t frame) const {
    if (!in_use_) return;
    __builtin_prefetch(row(frame));
    __builtin_prefetch(row(frame) + kLandmarks);
  }

 private:
  float bound_with(int i, std::uint32_t from, std::uint32_t goal) const;

  const float* row(std::uint32_t frame) const { return &table_[static_cast<std::size_t>(frame) * 2 * kLandmarks]; }
  float from_landmark(std::uint32_t frame, int i) const { return table_[static_cast<std::size_t>(frame) * 2 * kLandmarks + i]; }
  float to_landmark(std::uint32_t frame, int i) const { return table_[(static_cast<std::size_t>(frame) * 2 + 1) * kLandmarks + i]; }

  // Per frame, d(L_i, frame) for every i then d(frame, L_i): one frame's bounds in one cache line.
  std::vector<float> table_;
  std::vector<std::uint32_t> landmarks_;
  bool in_use_ = false;            // set_goal() found landmarks, and clear_goal() has not been called
  int active_[kActive] = {};
  float goal_from_[kActive] = {};  // d(L, goal) of the active landmarks
  float goal_to_[kActive] = {};    // d(goal, L)
  float start_from_[kActive] = {}; // d(L, start)
  float start_to_[kActive] = {};   // d(start, L)
};

}  // namespace kiosk::planner
