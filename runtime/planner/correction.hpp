// Where the fingertip should be and how strongly to correct it (paper, step 3). During a leg's
// trace the target is a point on the leg that only moves forward: the captured fingertip's
// projection onto the leg, never behind where it was, and never lagging the time through the
// trace by more than `max_lag`. While approaching a leg the target is its start point. The
// weight is full while the captured fingertip touches the board near the target and fades to
// none as the hand leaves the board or is far from the leg, so a hand on its way to or from
// the board keeps its captured motion; it changes at a bounded rate so it never pops.
#pragma once

#include <Eigen/Core>

#include "planner/segment.hpp"
#include "planner/timeline.hpp"
#include "planner/variant.hpp"

namespace kiosk::planner {

struct CorrectionSettings {
  float contact_m = 0.03f;  // n at or below this: touching, full weight
  float away_m = 0.15f;     // n at or above this: hand away from the board, no weight
  float near_m = 0.45f;     // in-plane distance to the target with full weight
  float far_m = 0.80f;      // ... and with none
  float max_lag = 0.2f;     // how far (fraction of the leg) the target may lag the time
  float weight_rate_per_s = 8.0f;
  // ... and no faster than moves the corrected fingertip (weight × the captured fingertip's
  // distance to the target) at this speed while explaining: a weight change moves the arm like
  // a transition.
  float weight_max_tip_speed_m_s = 0.6f;
  float wall_min_z_m = 0.003f;  // the fingertip's closest approach to the wall plane
};

struct CorrectionGoal {
  Eigen::Vector3f target_uvn = Eigen::Vector3f::Zero();  // board frame
  float weight = 0;                                      // smoothed, 0..1
};

class FingertipCorrector {
 public:
  explicit FingertipCorrector(CorrectionSettings settings = {}) : settings_(settings) {}

  void reset();
  // `leg` is the segment of entry.leg (null when not explaining); captured_uvn the fingertip of
  // the played frame in the board frame.
  CorrectionGoal update(Variant variant, const TimelineEntry& entry, const BoardSegment* leg,
                        const Eigen::Vector3f& captured_uvn, float dt_s);
  const CorrectionSettings& settings() const { return settings_; }

 private:
  float raw_weight(const Eigen::Vector3f& captured_uvn, const Eigen::Vector2f& target_uv) const;

  CorrectionSettings settings_;
  int leg_ = -1;
  Phase phase_ = Phase::kIdle;
  float s_ = 0;  // where the trace target is along the leg
  float weight_ = 0;
  Eigen::Vector2f last_target_uv_ = Eigen::Vector2f::Zero();
  Eigen::Vector3f last_target_uvn_ = Eigen::Vector3f::Zero();
  Eigen::Vector2f approach_from_uv_ = Eigen::Vector2f::Zero();
  bool approach_from_valid_ = false;  // the hand was up at the board when this approach began
};

// 0 at edge0, 1 at edge1, smooth in between (edge0 may be larger than edge1).
float smoothstep(float edge0, float edge1, float x);
// 10τ³ − 15τ⁴ + 6τ⁵: the minimum-jerk profile (Flash & Hogan 1985).
float minimum_jerk(float tau);

}  // namespace kiosk::planner
