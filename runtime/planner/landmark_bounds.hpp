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
//
// The distances are kept as 16-bit multiples of a quantum q (the largest finite one / 65534;
// unreachable is 65535: capping keeps the triangle inequality), so that one frame's 32 fit one
// cache line. Rounding down moves each bound by less than q either way, so a bound subtracts q
// and both are scaled by dt / (dt + 2q): every edge plays at least one frame (costs ≥ dt), so a
// bound's change along an edge still never exceeds the edge's cost, and A* from both ends stays
// exact. (On the default content q is 0.14 ms, the scale 0.99.)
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
    const Row& r = table_[frame];
    float b = 0.0f;
    for (int k = 0; k < kActive; ++k)
      b = std::max(b, std::max(goal_from_[k] - from_landmark(r, active_[k]), to_landmark(r, active_[k]) - goal_to_[k]));
    return scale_ * std::max(0.0f, b - quantum_);
  }

  // For a search from both ends: half of (the bound to the goal − the bound from the start).
  // Its differences along an edge never exceed the edge's cost, either way, so both halves of
  // the search can use it as their A* bound (Ikeda et al.'s average potential).
  float potential(std::uint32_t frame) const {
    if (!in_use_) return 0.0f;
    const Row& r = table_[frame];
    float to_goal = 0.0f, from_start = 0.0f;
    for (int k = 0; k < kActive; ++k) {
      float f = from_landmark(r, active_[k]), t = to_landmark(r, active_[k]);
      to_goal = std::max(to_goal, std::max(goal_from_[k] - f, t - goal_to_[k]));
      from_start = std::max(from_start, std::max(f - start_from_[k], start_to_[k] - t));
    }
    return scale_ * 0.5f * (to_goal - from_start);
  }

  // Asks for a frame's distances ahead of bound() or potential() (one cache line).
  void prefetch(std::uint32_t frame) const {
    if (in_use_) __builtin_prefetch(&table_[frame]);
  }

 private:
  float bound_with(int i, std::uint32_t from, std::uint32_t goal) const;
  void quantise(const std::vector<float>& exact, float dt_s);

  // Per frame, d(L_i, frame) for every i then d(frame, L_i), in quanta.
  struct alignas(64) Row {
    std::uint16_t d[2 * kLandmarks];
  };
  float from_landmark(const Row& r, int i) const { return static_cast<float>(r.d[i]) * quantum_; }
  float to_landmark(const Row& r, int i) const { return static_cast<float>(r.d[kLandmarks + i]) * quantum_; }

  std::vector<Row> table_;
  float quantum_ = 1.0f;  // seconds-equivalent per unit of table_
  float scale_ = 1.0f;    // dt / (dt + 2 quantum_)
  std::vector<std::uint32_t> landmarks_;
  bool in_use_ = false;  // set_goal() found landmarks, and clear_goal() has not been called
  int active_[kActive] = {};
  float goal_from_[kActive] = {};   // d(L, goal) of the active landmarks
  float goal_to_[kActive] = {};     // d(goal, L)
  float start_from_[kActive] = {};  // d(L, start)
  float start_to_[kActive] = {};    // d(start, L)
};

}  // namespace kiosk::planner
