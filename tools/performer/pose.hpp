// From a take's plan to the skeleton pose at one instant: pelvis over the feet (height limited
// so planted feet are always reachable), trunk twist toward the visitor or the target, head and
// gaze, the pointing arm by two-bone IK with a natural elbow swivel and a pointing hand, the
// other arm relaxed or gesturing, legs by two-bone IK onto planted or swinging feet.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "performer/plan.hpp"
#include "skeleton/skeleton.hpp"

namespace kiosk::performer {

using Quat = Eigen::Quaterniond;

struct WorldPose {
  Vec3 root_position{0, 0, 0};  // world, metres
  std::vector<Quat> local;      // one per joint; local[0] is the root's world rotation
  std::vector<Vec3> positions;  // world joint positions (for tests and the planner's checks)
};

class PoseSolver {
 public:
  PoseSolver(const Body& body, const Skeleton& skeleton);
  void solve(const TakePlan& plan, double t_s, WorldPose& out);

 private:
  void set_global(int j, const Quat& global);
  void set_local(int j, const Quat& local);
  void solve_pelvis(const TakePlan& plan, double t);
  void solve_trunk(const TakePlan& plan, double t);
  void solve_head(const TakePlan& plan, double t);
  void solve_right_arm(const TakePlan& plan, double t);
  void solve_left_arm(const TakePlan& plan, double t);
  void solve_leg(bool left, const Vec3& ankle, double yaw, double pitch);

  Body body_;
  std::vector<Vec3> offsets_;
  std::vector<int> parents_;
  std::vector<Quat> rot_;  // world rotations
  std::vector<Vec3> pos_;  // world positions
  std::vector<Quat> local_;
  Vec3 left_ankle_{0, 0, 0}, right_ankle_{0, 0, 0};
  double left_yaw_ = 0, right_yaw_ = 0, left_pitch_ = 0, right_pitch_ = 0;
};

}  // namespace kiosk::performer
