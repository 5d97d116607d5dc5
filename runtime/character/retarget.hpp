// Retargeting the capture's pose onto a character, per tick and without allocation: each
// character bone with a humanoid role takes the world rotation of the capture bone with the same
// role, corrected by both sides' rest-pose differences (humanoid.hpp: the bind directions turned
// onto one canonical rest), so a T-pose character follows an arms-down capture; bones without a
// role keep their bind pose relative to their parent. Positions come from the character's own
// bone lengths; the hips follow the capture's, their height scaled by the two hip heights.
//
// Then the fingertip: the character's arm is another length than the performer's, so its
// fingertip lands elsewhere. The planner's pointing target is the capture's (corrected)
// fingertip; the character's arm is moved onto it by the planner's own arm IK
// (planner::ArmIkJob: damped least squares over clavicle, shoulder, elbow, wrist, joint limits,
// never through the wall) on the character's skeleton. The IK target stays on the route
// whatever the character's proportions.
//
//   C_j(t) = Q_c(t) * Q_c(rest)^-1 * K_capture[c]^-1 * K_character[j] * C_j(bind)
//
// with Q the capture's world rotations, K the rest differences, C the character's.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <span>
#include <vector>

#include "character/character_view.hpp"
#include "core/result.hpp"
#include "planner/arm_chain.hpp"
#include "skeleton/skeleton.hpp"

namespace kiosk::character {

struct RetargetInput {
  std::span<const Eigen::Vector3f> capture_positions_world;  // one per capture joint
  std::span<const Eigen::Quaternionf> capture_rotations_world;
  const Eigen::Vector3f* gaze_target_world = nullptr;  // the eyes turn towards it (null: with the head)
  bool fit_fingertip = true;                           // the arm IK onto the capture's fingertip
};

struct RetargetOutput {
  std::span<Eigen::Vector3f> positions_world;  // one per character joint, caller-owned
  std::span<Eigen::Quaternionf> rotations_world;
  Eigen::Vector3f fingertip_world = Eigen::Vector3f::Zero();         // the character's, after the IK
  Eigen::Vector3f fingertip_target_world = Eigen::Vector3f::Zero();  // the capture's
  float fingertip_error_m = 0;
};

class Retargeter {
 public:
  // `capture_fingertip`: the capture's pointing end site (the motion blob's fingertip joint).
  // Fails when the capture lacks a bone the character's required ones need (hips, arms, legs)
  // or the character's arm chain cannot be found.
  static Result<Retargeter> create(const CharacterView& character, const Skeleton& capture, int capture_fingertip);

  void run(const RetargetInput& in, RetargetOutput& out);

  int joint_count() const { return static_cast<int>(parents_.size()); }
  const Skeleton& skeleton() const { return skeleton_; }
  float hip_height_scale() const { return hip_scale_; }
  // How many character bones follow a capture bone.
  int mapped_count() const;

 private:
  void solve_rotations(const RetargetInput& in, RetargetOutput& out);
  void aim_eyes(const Eigen::Vector3f& target, RetargetOutput& out) const;
  void fit_fingertip(RetargetOutput& out);
  void forward_kinematics(RetargetOutput& out);

  Skeleton skeleton_;  // the character's (rest offsets: bind translations)
  std::vector<int> parents_;
  std::vector<int> capture_of_;             // per character joint: the capture joint it follows, or -1
  std::vector<Eigen::Quaternionf> offset_;  // per mapped joint: Q_c(rest)^-1 K_q^-1 K_c C(bind)
  std::vector<Eigen::Quaternionf> bind_local_;
  std::vector<Eigen::Quaternionf> bind_rotation_;
  std::vector<Eigen::Vector3f> bind_position_;
  std::vector<bool> above_hips_;  // ancestors of the hips (an armature root): carried with them
  int hips_ = -1, capture_hips_ = -1, capture_fingertip_ = -1;
  int left_eye_ = -1, right_eye_ = -1;
  float hip_scale_ = 1;
  planner::ArmChain chain_;
  bool has_chain_ = false;
  std::vector<Eigen::Quaternionf> local_;  // per tick scratch, sized at create
};

}  // namespace kiosk::character
