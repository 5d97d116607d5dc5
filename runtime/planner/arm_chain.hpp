// The pointing arm as a chain of joints, found from the fingertip end site: walk up the parents
// until the joint that branches (the chest: neck and both clavicles hang from it). The IK moves
// only these joints; each gets a role that decides how it may move.
#pragma once

#include <array>
#include <cstdint>

#include "core/result.hpp"
#include "skeleton/skeleton.hpp"

namespace kiosk::planner {

enum class ArmRole : std::uint8_t { kClavicle, kShoulder, kElbow, kWrist, kFinger };

inline constexpr int kMaxArmJoints = 12;

struct ArmChain {
  int fingertip = -1;                       // the end site that points
  int count = 0;                            // joints from the chain root down to the fingertip's parent
  std::array<int, kMaxArmJoints> joints{};  // root (clavicle or shoulder) first
  std::array<ArmRole, kMaxArmJoints> roles{};
  float full_reach_m = 0;  // shoulder joint to fingertip, arm straight (sum of bone lengths)
  int shoulder_index = 0;  // index in `joints` of the kShoulder joint
};

// Fails when the fingertip is not an end site, or the chain is shorter than shoulder, elbow,
// wrist (3 joints) or longer than kMaxArmJoints.
Result<ArmChain> find_arm_chain(const Skeleton& skeleton, int fingertip);

}  // namespace kiosk::planner
