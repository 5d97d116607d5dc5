// The performer's body: a full human skeleton whose proportions come from Drillis & Contini
// (1966) fractions of standing height H (../shared/reference/human-motion.md), and the
// joint indices the synthesis code uses.
//
// Rest pose (all rotations identity) is quiet standing in the body frame: x to the person's
// left, y up, z forward; arms hang straight down with the palms facing the thighs, feet flat.
#pragma once

#include <Eigen/Core>

#include "skeleton/skeleton.hpp"

namespace kiosk::performer {

// Joint indices of make_skeleton(); end sites are named "<parent>_end" like the BVH importer
// names them, so a written take re-reads with the same names.
enum Joint : int {
  kHips,
  kSpine,
  kChest,
  kNeck,
  kHead,
  kHeadEnd,
  kLeftCollar,
  kLeftShoulder,
  kLeftElbow,
  kLeftWrist,
  kLeftHandEnd,
  kRightCollar,
  kRightShoulder,
  kRightElbow,
  kRightWrist,
  kRightIndex1,
  kRightIndex2,
  kRightIndex3,
  kRightIndexTip,
  kLeftHip,
  kLeftKnee,
  kLeftAnkle,
  kLeftToe,
  kLeftToeEnd,
  kRightHip,
  kRightKnee,
  kRightAnkle,
  kRightToe,
  kRightToeEnd,
  kJointCount
};

struct Body {
  double height_m = 1.70;
  // Segment lengths (metres) derived from height_m.
  double upper_arm_m = 0, forearm_m = 0, hand_to_knuckle_m = 0, index_m = 0;
  double thigh_m = 0, shank_m = 0, ankle_height_m = 0, hip_height_m = 0, root_height_m = 0;
  double shoulder_height_m = 0, shoulder_half_width_m = 0, hip_half_width_m = 0;

  // Shoulder to index fingertip with the arm straight, and the comfortable part of it (80 %,
  // beyond which people lean, turn or step: human-motion.md "Reaching and pointing").
  double full_reach_m() const { return upper_arm_m + forearm_m + hand_to_knuckle_m + index_m; }
  double comfortable_reach_m() const { return 0.8 * full_reach_m(); }
};

Body make_body(double height_m);

// The skeleton of `body` (names, parents, rest offsets in metres).
Skeleton make_skeleton(const Body& body);

// Joint-role names for dataset.toml [skeleton.joints] (role -> joint name of make_skeleton()).
std::vector<std::pair<std::string, std::string>> joint_roles();

}  // namespace kiosk::performer
