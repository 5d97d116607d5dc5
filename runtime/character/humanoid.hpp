// The humanoid bone set both sides of retargeting speak: VRM 1.0's humanBones names (0.x names
// mapped onto them), the canonical capture rest direction of each bone, which bone's position
// gives a bone its direction, and the roles of a capture or plain glTF skeleton found from its
// joint names (the project's capture, CMU, Bandai-Namco, Unreal / Mixamo style names).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "skeleton/skeleton.hpp"

namespace kiosk::character {

enum class HumanBone : int {
  kHips,
  kSpine,
  kChest,
  kUpperChest,
  kNeck,
  kHead,
  kLeftEye,
  kRightEye,
  kJaw,
  kLeftUpperLeg,
  kLeftLowerLeg,
  kLeftFoot,
  kLeftToes,
  kRightUpperLeg,
  kRightLowerLeg,
  kRightFoot,
  kRightToes,
  kLeftShoulder,
  kLeftUpperArm,
  kLeftLowerArm,
  kLeftHand,
  kRightShoulder,
  kRightUpperArm,
  kRightLowerArm,
  kRightHand,
  kLeftThumbMetacarpal,
  kLeftThumbProximal,
  kLeftThumbDistal,
  kLeftIndexProximal,
  kLeftIndexIntermediate,
  kLeftIndexDistal,
  kLeftMiddleProximal,
  kLeftMiddleIntermediate,
  kLeftMiddleDistal,
  kLeftRingProximal,
  kLeftRingIntermediate,
  kLeftRingDistal,
  kLeftLittleProximal,
  kLeftLittleIntermediate,
  kLeftLittleDistal,
  kRightThumbMetacarpal,
  kRightThumbProximal,
  kRightThumbDistal,
  kRightIndexProximal,
  kRightIndexIntermediate,
  kRightIndexDistal,
  kRightMiddleProximal,
  kRightMiddleIntermediate,
  kRightMiddleDistal,
  kRightRingProximal,
  kRightRingIntermediate,
  kRightRingDistal,
  kRightLittleProximal,
  kRightLittleIntermediate,
  kRightLittleDistal,
  kCount
};
inline constexpr int kHumanBoneCount = static_cast<int>(HumanBone::kCount);

// VRM 1.0 name ("leftUpperArm"); from_vrm_name also takes the 0.x thumb names
// (thumbProximal/Intermediate/Distal -> Metacarpal/Proximal/Distal when `vrm0`).
std::string_view vrm_name(HumanBone bone);
std::optional<HumanBone> from_vrm_name(std::string_view name, bool vrm0 = false);

// The direction of the bone (joint -> its child bone) in the canonical capture rest pose, world
// frame (x to the figure's left, y up, z forward): arms and legs hang down, spine and head up,
// feet, toes and eyes forward, shoulders (clavicles) outward.
Eigen::Vector3f canonical_direction(HumanBone bone);

// The bones whose joint position gives `bone` its direction, nearest first (hips -> spine,
// chest, ...). Empty for bones that take their parent's difference (head, eyes, jaw, toes,
// distal phalanges keep their parent's).
std::span<const HumanBone> direction_children(HumanBone bone);

// The role of each joint of a skeleton from its joint names (or -1): the project's capture
// names (Hips, LeftCollar, LeftShoulder = upper arm, LeftHip = thigh, RightIndex1..3), CMU
// (LeftShoulder = clavicle when LeftArm exists, LeftUpLeg, LeftForeArm, LeftToeBase),
// Bandai-Namco (UpperArm_L, LowerLeg_R, Toes_L), Unreal (pelvis, clavicle_l, upperarm_l,
// thigh_r, calf_l, ball_l, index_01_r) and Mixamo ("mixamorig:" prefix). Each role at most once
// (the first joint in order wins).
std::vector<int> roles_from_names(const Skeleton& skeleton);

// roles[j] per joint; the joint with each role, or -1.
std::vector<int> joints_by_role(std::span<const int> roles);

// The rotation that turns each joint's bone direction in `model_positions` (the skeleton's rest
// or bind pose, model space) onto canonical_direction(role); for joints without a role or a
// direction child, the parent's (identity at the root). One quaternion per joint.
std::vector<Eigen::Quaternionf> rest_differences(const Skeleton& skeleton, std::span<const int> roles,
                                                 std::span<const Eigen::Vector3f> model_positions);

}  // namespace kiosk::character
