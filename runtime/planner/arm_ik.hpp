// Fingertip correction: moves the pointing arm so the fingertip reaches a target, staying close
// to the captured pose and inside joint limits, and never letting the fingertip into the wall.
//
// Why damped least squares rather than analytic two-bone IK: the chain has a clavicle and a
// wrist besides shoulder and elbow, and the correction must share itself over all of them in
// proportion to how stiff each is (a person shrugs a little, bends the wrist a little) while the
// captured pose pulls every joint back. A weighted, regularised DLS does that in one small
// solve (8 degrees of freedom, a few microseconds), and its per-DOF deviations are where joint
// limits are enforced. Analytic two-bone IK would put the whole correction on shoulder + elbow.
//
// A job in the ozz sense: fill the inputs, call run(), read the outputs. No allocation.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <span>

#include "planner/arm_chain.hpp"
#include "skeleton/skeleton.hpp"

namespace kiosk::planner {

struct ArmIkSettings {
  int iterations = 24;
  float tolerance_m = 0.0005f;
  float damping = 0.05f;         // λ: keeps steps small near singular (straight-arm) poses
  float pull_to_capture = 0.3f;  // share of each DOF's deviation undone per iteration, in the null space
  // Relative stiffness per role (a stiffer joint takes less of the correction).
  float stiffness_clavicle = 6.0f;
  float stiffness_shoulder = 1.0f;
  float stiffness_elbow = 1.2f;
  float stiffness_wrist = 3.0f;
  // Limits on the deviation from the captured pose per DOF (radians) and on the elbow's
  // flexion (human-motion.md: elbow flexion 0–145°, clavicle elevation 40°).
  float max_clavicle_rad = 0.26f;
  float max_shoulder_rad = 2.8f;  // ik-only starts from a hanging arm
  float max_wrist_rad = 0.6f;
  float elbow_min_flexion_rad = 0.14f;  // 8°: people do not lock the elbow, and the hinge stays defined
  float elbow_max_flexion_rad = 2.53f;
};

struct ArmIkJob {
  // Inputs.
  const Skeleton* skeleton = nullptr;
  const ArmChain* chain = nullptr;
  Eigen::Vector3f chain_parent_position_m = Eigen::Vector3f::Zero();  // model space (= world: wall z = 0)
  Eigen::Quaternionf chain_parent_rotation = Eigen::Quaternionf::Identity();
  Eigen::Vector3f target_m = Eigen::Vector3f::Zero();  // model space
  float weight = 1.0f;        // 0 keeps the captured fingertip, 1 goes all the way to the target
  float wall_min_z_m = 0.0f;  // the fingertip stays at z >= this (in front of the wall)
  ArmIkSettings settings;
  // In/out: the whole pose's local rotations; only the chain's joints change.
  std::span<Eigen::Quaternionf> local_rotations;

  // Outputs.
  Eigen::Vector3f fingertip_m = Eigen::Vector3f::Zero();  // after the correction, model space
  Eigen::Vector3f goal_m = Eigen::Vector3f::Zero();       // what it aimed for (weighted, wall-clamped)
  float error_m = 0;                                      // |fingertip - goal|
  bool reached = false;

  bool validate() const;
  // Returns false when validate() fails; the pose is then untouched.
  bool run();
};

// Positions of the chain's joints and its fingertip (model space) for the current local
// rotations; `out` needs chain.count + 1 entries. Used by run() and by tests.
void arm_chain_positions(const Skeleton& skeleton, const ArmChain& chain, const Eigen::Vector3f& parent_position,
                         const Eigen::Quaternionf& parent_rotation, std::span<const Eigen::Quaternionf> local_rotations,
                         std::span<Eigen::Vector3f> out_positions, std::span<Eigen::Quaternionf> out_rotations);

}  // namespace kiosk::planner
