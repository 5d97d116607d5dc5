#include "planner/arm_chain.hpp"

#include <algorithm>
#include <string>

namespace kiosk::planner {
namespace {

// How far the subtree of `joint` reaches from the joint's own origin in the rest pose (sum of
// offsets along the longest path down).
float subtree_reach_m(const Skeleton& skeleton, int joint) {
  float best = 0;
  for (int c = joint + 1; c < skeleton.joint_count(); ++c)
    if (skeleton.parents[c] == joint)
      best = std::max(best, skeleton.rest_offsets[c].norm() + subtree_reach_m(skeleton, c));
  return best;
}

// The chest branches into neck and arms; a hand branches only into short fingers. A sibling
// limb longer than this marks the top of the arm.
constexpr float kLimbReachM = 0.2f;

bool parent_branches_into_a_limb(const Skeleton& skeleton, int joint) {
  int parent = skeleton.parents[joint];
  for (int c = parent + 1; c < skeleton.joint_count(); ++c)
    if (c != joint && skeleton.parents[c] == parent &&
        skeleton.rest_offsets[c].norm() + subtree_reach_m(skeleton, c) > kLimbReachM)
      return true;
  return false;
}

// Chains of 4 or more joints start at the clavicle (shoulder girdle); 3-joint chains at the
// shoulder. Everything past the wrist is finger, kept rigid: a pointing finger is extended.
void assign_roles(ArmChain& chain) {
  int first = chain.count >= 4 ? 1 : 0;
  if (first == 1) chain.roles[0] = ArmRole::kClavicle;
  chain.shoulder_index = first;
  chain.roles[first] = ArmRole::kShoulder;
  chain.roles[first + 1] = ArmRole::kElbow;
  chain.roles[first + 2] = ArmRole::kWrist;
  for (int i = first + 3; i < chain.count; ++i) chain.roles[i] = ArmRole::kFinger;
}

}  // namespace

Result<ArmChain> find_arm_chain(const Skeleton& skeleton, int fingertip) {
  if (fingertip <= 0 || fingertip >= skeleton.joint_count() || !skeleton.is_end_site[fingertip])
    return make_error("arm chain: joint " + std::to_string(fingertip) + " is not a fingertip end site");
  int reversed[kMaxArmJoints];
  int count = 0;
  for (int j = skeleton.parents[fingertip]; j > 0; j = skeleton.parents[j]) {
    if (count == kMaxArmJoints) return make_error("arm chain: more than 12 joints above the fingertip");
    reversed[count++] = j;
    if (parent_branches_into_a_limb(skeleton, j)) break;
  }
  if (count < 3) return make_error("arm chain: fewer than 3 joints (shoulder, elbow, wrist) above the fingertip");

  ArmChain chain;
  chain.fingertip = fingertip;
  chain.count = count;
  for (int i = 0; i < count; ++i) chain.joints[i] = reversed[count - 1 - i];
  assign_roles(chain);
  for (int i = chain.shoulder_index + 1; i < count; ++i)
    chain.full_reach_m += skeleton.rest_offsets[chain.joints[i]].norm();
  chain.full_reach_m += skeleton.rest_offsets[fingertip].norm();
  return chain;
}

}  // namespace kiosk::planner
