#include "planner/correction.hpp"

#include <algorithm>

namespace kiosk::planner {

float smoothstep(float edge0, float edge1, float x) {
  float t = std::clamp((x - edge0) / (edge1 - edge0), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

float minimum_jerk(float tau) {
  float t = std::clamp(tau, 0.0f, 1.0f);
  return t * t * t * (10.0f - 15.0f * t + 6.0f * t * t);
}

void FingertipCorrector::reset() {
  leg_ = -1;
  phase_ = Phase::kIdle;
  s_ = 0;
  weight_ = 0;
  approach_from_valid_ = false;
}

float FingertipCorrector::raw_weight(const Eigen::Vector3f& captured_uvn, const Eigen::Vector2f& target_uv) const {
  float board = smoothstep(settings_.away_m, settings_.contact_m, captured_uvn.z());
  float near = smoothstep(settings_.far_m, settings_.near_m, (captured_uvn.head<2>() - target_uv).norm());
  return board * near;
}

CorrectionGoal FingertipCorrector::update(Variant variant, const TimelineEntry& entry, const BoardSegment* leg,
                                          const Eigen::Vector3f& captured_uvn, float dt_s) {
  if (entry.leg != leg_ || entry.phase != phase_) {
    s_ = 0;
    approach_from_uv_ = last_target_uv_;
    approach_from_valid_ = weight_ > 0.5f;
  }
  leg_ = entry.leg;
  phase_ = entry.phase;
  CorrectionGoal goal;
  float wanted = 0;
  if (leg != nullptr && entry.phase == Phase::kTrace) {
    s_ = std::max({s_, leg->project(captured_uvn.head<2>()), entry.progress - settings_.max_lag});
    if (variant == Variant::kIkOnly) s_ = minimum_jerk(entry.progress);
    goal.target_uvn << leg->at(s_), 0.0f;
    wanted = variant == Variant::kIkOnly ? 1.0f : raw_weight(captured_uvn, leg->at(s_));
  } else if (leg != nullptr && entry.phase == Phase::kApproach) {
    // A hand still held at the board moves its target from where it was to the leg's start
    // (minimum jerk over the approach) rather than jumping there.
    goal.target_uvn << leg->start_uv, 0.0f;
    if (approach_from_valid_)
      goal.target_uvn.head<2>() =
          approach_from_uv_ + minimum_jerk(entry.progress) * (leg->start_uv - approach_from_uv_);
    wanted = raw_weight(captured_uvn, goal.target_uvn.head<2>());
    // ik-only: from the hanging arm for the first leg; later the hand stays up.
    if (variant == Variant::kIkOnly) wanted = approach_from_valid_ ? 1.0f : minimum_jerk(entry.progress);
  } else {
    goal.target_uvn = last_target_uvn_;  // no leg: the hand leaves from where it was
  }
  last_target_uv_ = goal.target_uvn.head<2>();
  last_target_uvn_ = goal.target_uvn;
  if (variant == Variant::kNoCorrection) wanted = 0;
  // ik-only's weight is its own reach profile while it explains; otherwise, and for the graph
  // variants, the weight changes at a bounded rate.
  // While explaining, also bounded by the fingertip speed it adds; with no leg the hand is
  // let go at the plain rate.
  float gap_m = (goal.target_uvn - captured_uvn).norm();
  float tip_rate =
      leg != nullptr ? settings_.weight_max_tip_speed_m_s / std::max(gap_m, 1e-3f) : settings_.weight_rate_per_s;
  float rate = std::min(settings_.weight_rate_per_s, tip_rate) * dt_s;
  bool profile = variant == Variant::kIkOnly && leg != nullptr && entry.phase != Phase::kIdle;
  weight_ = profile ? wanted : weight_ + std::clamp(wanted - weight_, -rate, rate);
  goal.weight = weight_;
  return goal;
}

}  // namespace kiosk::planner
