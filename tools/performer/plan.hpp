// A take's plan: everything the performer decided, as channels over time in the world frame
// (metres; x along the wall, y up, z into the room). script.cpp fills it, pose.cpp turns it
// into a skeleton pose per frame, take_writer.cpp writes it out.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "performer/body.hpp"
#include "performer/gaze.hpp"
#include "performer/timing.hpp"

namespace kiosk::performer {

using Vec3 = Eigen::Vector3d;

struct Span {
  double start_s = 0, end_s = 0;
  std::string label;
};

// One foot lifted at start_s and put down at end_s (ankle position on the floor, world yaw).
struct FootStep {
  double start_s = 0, end_s = 0;
  Vec3 from{0, 0, 0}, to{0, 0, 0};
  double yaw_from = 0, yaw_to = 0;
  double lift_m = 0.05;
};

struct FootPlan {
  Vec3 start{0, 0, 0};  // ankle on the floor (y = ankle height)
  double start_yaw = 0;
  std::vector<FootStep> steps;  // in time order, non-overlapping
};

// Where the feet are and where the pelvis is between them.
struct Stance {
  Vec3 centre{0, 0, 0};  // on the floor
  double yaw = 0;        // world yaw of the body (facing = (sin yaw, 0, cos yaw))
};

struct TakePlan {
  std::string name;
  double duration_s = 0;
  std::vector<Span> states;                        // the explanation states, covering [0, duration)
  std::vector<Span> contacts;                      // fingertip on the board, labelled "touch"
  int far_reaches = 0, far_reaches_with_step = 0;  // the planner's own count (the check recounts)

  // Right arm: the fingertip target is lerp(rest tip, arm_target, arm_blend) + lift along +z.
  Channel<Vec3> arm_target{Vec3(0.5, 1.3, 0.3)};
  Channel<double> arm_blend{0.0};
  Channel<double> lift_m{0.0};
  Channel<double> pointing{0.0};  // hand shape: 0 relaxed, 1 index extended
  Channel<double> on_board{0.0};  // 1 while the target is on the board (finger angled into it)

  GazePlan gaze;                      // head gaze shifts (points or the visitor)
  Channel<double> bow_rad{0.0};       // trunk flexion
  Channel<double> nod_rad{0.0};       // extra head flexion
  Channel<double> left_gesture{0.0};  // 0 relaxed, 1 open hand toward the visitor

  FootPlan left_foot, right_foot;
  Channel<Vec3> pelvis_xz{Vec3(0, 0, 0)};  // pelvis centre over the floor (y ignored)
  Channel<double> pelvis_yaw{0.0};

  Channel<Vec3> visitor_root{Vec3(0.6, 0.95, 1.5)};  // the visitor's hips
  // The visitor's eyes above their hips; 0.62 m for an adult.
  Vec3 visitor_face(double t) const { return visitor_root.at(t) + Vec3(0, 0.62, 0); }

  // Per-take style: small differences of one performer between takes.
  double sway_phase = 0, breath_period_s = 4.0, elbow_swivel = 0.5, height_jitter = 0;
};

}  // namespace kiosk::performer
