// Standing and stepping: where the feet go for a stance, where the right shoulder is then,
// and side-steps between stances with the weight shifted onto the stance leg first and the
// feet planted (not moving at all) between steps.
#pragma once

#include "performer/plan.hpp"

namespace kiosk::performer {

inline Vec3 facing_of(double yaw) { return {std::sin(yaw), 0, std::cos(yaw)}; }
inline Vec3 left_of(double yaw) { return {std::cos(yaw), 0, -std::sin(yaw)}; }  // body +x

// Ankle positions on the floor for a stance (half spacing in metres, toe-out for the yaws).
Vec3 foot_position(const Body& body, const Stance& stance, bool left);
double foot_yaw(const Stance& stance, bool left);

// The right shoulder of an upright body standing in `stance` (no trunk twist).
Vec3 right_shoulder_at(const Body& body, const Stance& stance);

// Where to stand to point at `board_points` with the right hand: beside them, the right
// shoulder 0.22 m right of their middle and at least 0.12 m right of the rightmost (the torso
// and the upper arm right of what is pointed at) and 0.38 m from the wall, facing along the
// wall and opened by `open_rad` toward the room.
Stance stance_for(const Body& body, const std::vector<Vec3>& board_points, double open_rad);

// True when every point is within the comfortable part of the reach (`reach_fraction` of the
// comfortable reach) and in front of the right shoulder.
bool stance_reaches(const Body& body, const Stance& stance, const std::vector<Vec3>& points, double reach_fraction);

// Plans side-steps from `from` to `to` starting at `t0` (each foot step at most 0.32 m,
// 0.45–0.6 s, the weight shifted to the stance foot first); returns the time the last foot
// lands and the weight is centred again.
double plan_steps(const Body& body, const Stance& from, const Stance& to, double t0, Rng& rng, TakePlan& plan);

// Ankle position and yaw of a foot at time t (planted unless inside a step).
struct FootState {
  Vec3 ankle{0, 0, 0};
  double yaw = 0;
  double pitch = 0;  // toe-down pitch while swinging
  bool planted = true;
};
FootState foot_at(const FootPlan& foot, double t);

}  // namespace kiosk::performer
