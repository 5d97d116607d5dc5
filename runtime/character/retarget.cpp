#include "character/retarget.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "character/humanoid.hpp"
#include "planner/arm_ik.hpp"

namespace kiosk::character {
namespace {

Eigen::Quaternionf quat(const float (&q)[4]) { return Eigen::Quaternionf(q[3], q[0], q[1], q[2]); }
Eigen::Vector3f vec(const float (&v)[3]) { return {v[0], v[1], v[2]}; }

// The capture's rest pose: all local rotations identity (BVH), positions by offsets.
std::vector<Eigen::Vector3f> rest_positions(const Skeleton& s) {
  std::vector<Eigen::Vector3f> p(static_cast<std::size_t>(s.joint_count()));
  for (int j = 0; j < s.joint_count(); ++j) {
    const int parent = s.parents[static_cast<std::size_t>(j)];
    p[static_cast<std::size_t>(j)] = (parent < 0 ? Eigen::Vector3f::Zero() : p[static_cast<std::size_t>(parent)]) +
                                     s.rest_offsets[static_cast<std::size_t>(j)];
  }
  return p;
}

// The pointing arm from the humanoid roles: the path of joints from the clavicle (or upper
// arm) down to the fingertip's parent. The planner's find_arm_chain guesses the top of the arm
// from the limb lengths, which a character with big hands (fingers 20 cm from the wrist) fools.
std::optional<planner::ArmChain> chain_from_roles(const CharacterView& c) {
  const int tip = c.header().fingertip_joint;
  if (tip < 0) return std::nullopt;
  const auto& parents = c.skeleton().parents;
  int reversed[planner::kMaxArmJoints];
  planner::ArmRole roles[planner::kMaxArmJoints];
  int count = 0;
  bool reached_top = false;
  for (int j = parents[static_cast<std::size_t>(tip)]; j >= 0 && !reached_top;
       j = parents[static_cast<std::size_t>(j)]) {
    if (count == planner::kMaxArmJoints) return std::nullopt;
    const int role = c.joints()[static_cast<std::size_t>(j)].role;
    planner::ArmRole r = planner::ArmRole::kFinger;
    if (role == static_cast<int>(HumanBone::kRightHand)) r = planner::ArmRole::kWrist;
    if (role == static_cast<int>(HumanBone::kRightLowerArm)) r = planner::ArmRole::kElbow;
    if (role == static_cast<int>(HumanBone::kRightUpperArm)) r = planner::ArmRole::kShoulder;
    if (role == static_cast<int>(HumanBone::kRightShoulder)) r = planner::ArmRole::kClavicle, reached_top = true;
    // Without a clavicle the upper arm tops the chain.
    if (r == planner::ArmRole::kShoulder && c.joint_with_role(static_cast<int>(HumanBone::kRightShoulder)) < 0)
      reached_top = true;
    reversed[count] = j;
    roles[count++] = r;
  }
  if (!reached_top) return std::nullopt;
  planner::ArmChain chain;
  chain.fingertip = tip;
  chain.count = count;
  int seen = 0;
  for (int i = 0; i < count; ++i) {
    chain.joints[static_cast<std::size_t>(i)] = reversed[count - 1 - i];
    chain.roles[static_cast<std::size_t>(i)] = roles[count - 1 - i];
    if (chain.roles[static_cast<std::size_t>(i)] == planner::ArmRole::kShoulder) chain.shoulder_index = i;
    seen |= 1 << static_cast<int>(chain.roles[static_cast<std::size_t>(i)]);
  }
  const int needed = 1 << static_cast<int>(planner::ArmRole::kShoulder) |
                     1 << static_cast<int>(planner::ArmRole::kElbow) | 1 << static_cast<int>(planner::ArmRole::kWrist);
  if ((seen & needed) != needed) return std::nullopt;
  const auto& offsets = c.skeleton().rest_offsets;
  for (int i = chain.shoulder_index + 1; i < count; ++i)
    chain.full_reach_m += offsets[static_cast<std::size_t>(chain.joints[static_cast<std::size_t>(i)])].norm();
  chain.full_reach_m += offsets[static_cast<std::size_t>(tip)].norm();
  return chain;
}

constexpr float kReachSlackM = 0.002f;  // closer than this: the arm alone is enough
constexpr float kMaxStepM = 0.3f;
constexpr float kEyeMaxTurnRad = 0.45f;  // about 26°: beyond it the head turns, not the eyes

}  // namespace

Result<Retargeter> Retargeter::create(const CharacterView& character, const Skeleton& capture, int capture_fingertip) {
  Retargeter r;
  r.skeleton_ = character.skeleton();
  const auto joints = character.joints();
  const std::size_t n = joints.size();
  const auto capture_roles = roles_from_names(capture);
  const auto capture_by_role = joints_by_role(capture_roles);
  const auto capture_rest = rest_positions(capture);
  const auto capture_diff = rest_differences(capture, capture_roles, capture_rest);
  r.capture_hips_ = capture_by_role[static_cast<std::size_t>(HumanBone::kHips)];
  r.hips_ = character.joint_with_role(static_cast<int>(HumanBone::kHips));
  if (r.capture_hips_ < 0) return make_error("retarget: the capture skeleton has no hips joint the names give away");
  if (r.hips_ < 0) return make_error(character.name() + ": no hips joint");
  for (HumanBone b :
       {HumanBone::kRightUpperArm, HumanBone::kRightLowerArm, HumanBone::kRightHand, HumanBone::kLeftUpperLeg,
        HumanBone::kLeftLowerLeg, HumanBone::kRightUpperLeg, HumanBone::kRightLowerLeg})
    if (capture_by_role[static_cast<std::size_t>(b)] < 0)
      return make_error("retarget: the capture skeleton has no " + std::string(vrm_name(b)) + " joint");
  if (capture_fingertip < 0 || capture_fingertip >= capture.joint_count())
    return make_error("retarget: capture fingertip " + std::to_string(capture_fingertip) + " out of range");
  r.capture_fingertip_ = capture_fingertip;

  r.parents_.resize(n);
  r.capture_of_.assign(n, -1);
  r.offset_.assign(n, Eigen::Quaternionf::Identity());
  r.above_hips_.assign(n, false);
  for (std::size_t j = 0; j < n; ++j) {
    const CharacterJoint& jt = joints[j];
    r.parents_[j] = jt.parent;
    r.bind_local_.push_back(quat(jt.rest_rotation));
    r.bind_rotation_.push_back(quat(jt.bind_rotation_model));
    r.bind_position_.push_back(vec(jt.bind_position_model_m));
    if (jt.role < 0) continue;
    const int c = capture_by_role[static_cast<std::size_t>(jt.role)];
    if (c < 0) continue;
    r.capture_of_[j] = c;
    // The capture's rest rotations are identity (BVH rest pose).
    r.offset_[j] =
        (capture_diff[static_cast<std::size_t>(c)].conjugate() * quat(jt.to_canonical) * r.bind_rotation_.back())
            .normalized();
  }
  for (int a = r.parents_[static_cast<std::size_t>(r.hips_)]; a >= 0; a = r.parents_[static_cast<std::size_t>(a)])
    r.above_hips_[static_cast<std::size_t>(a)] = true;
  // Hip heights above the lowest joint of each rest pose (the feet).
  float capture_floor = 0;
  for (const auto& p : capture_rest) capture_floor = std::min(capture_floor, p.y());
  const float capture_hip = capture_rest[static_cast<std::size_t>(r.capture_hips_)].y() - capture_floor;
  const float character_hip = r.bind_position_[static_cast<std::size_t>(r.hips_)].y();
  if (!(capture_hip > 0.1f) || !(character_hip > 0.05f)) return make_error(character.name() + ": hips at no height");
  r.hip_scale_ = character_hip / capture_hip;
  r.left_eye_ = character.header().left_eye_joint;
  r.right_eye_ = character.header().right_eye_joint;
  if (character.header().fingertip_joint >= 0) {
    if (auto by_role = chain_from_roles(character)) {
      r.chain_ = *by_role;
    } else {
      auto chain = planner::find_arm_chain(r.skeleton_, character.header().fingertip_joint);
      if (!chain) return make_error(character.name() + ": " + chain.error().message);
      r.chain_ = *chain;
    }
    r.has_chain_ = true;
  }
  r.local_.assign(n, Eigen::Quaternionf::Identity());
  return r;
}

int Retargeter::mapped_count() const {
  return static_cast<int>(std::count_if(capture_of_.begin(), capture_of_.end(), [](int c) { return c >= 0; }));
}

void Retargeter::solve_rotations(const RetargetInput& in, RetargetOutput& out) {
  const auto h = static_cast<std::size_t>(hips_);
  const Eigen::Quaternionf hips_rot = in.capture_rotations_world[static_cast<std::size_t>(capture_hips_)] * offset_[h];
  const Eigen::Quaternionf carry = hips_rot * bind_rotation_[h].conjugate();  // bind -> now, for the armature above
  Eigen::Vector3f hips_pos = in.capture_positions_world[static_cast<std::size_t>(capture_hips_)];
  hips_pos.y() *= hip_scale_;
  for (std::size_t j = 0; j < parents_.size(); ++j) {
    const int p = parents_[j];
    if (j == h) {
      out.rotations_world[j] = hips_rot;
      out.positions_world[j] = hips_pos;
    } else if (above_hips_[j]) {
      out.rotations_world[j] = carry * bind_rotation_[j];
      out.positions_world[j] = hips_pos + carry * (bind_position_[j] - bind_position_[h]);
    } else if (capture_of_[j] >= 0) {
      out.rotations_world[j] = in.capture_rotations_world[static_cast<std::size_t>(capture_of_[j])] * offset_[j];
    } else {
      out.rotations_world[j] =
          p < 0 ? bind_rotation_[j] : out.rotations_world[static_cast<std::size_t>(p)] * bind_local_[j];
    }
  }
  // Local rotations for the forward kinematics (and the arm IK).
  for (std::size_t j = 0; j < parents_.size(); ++j) {
    const int p = parents_[j];
    local_[j] =
        p < 0 ? out.rotations_world[j]
              : (out.rotations_world[static_cast<std::size_t>(p)].conjugate() * out.rotations_world[j]).normalized();
  }
}

void Retargeter::forward_kinematics(RetargetOutput& out) {
  // The root's position such that the hips land where solve_rotations put them.
  const Eigen::Vector3f hips_target = out.positions_world[static_cast<std::size_t>(hips_)];
  const Eigen::Vector3f root = out.positions_world[0];
  local_to_model(skeleton_, PoseView{root, local_}, out.positions_world, out.rotations_world);
  const Eigen::Vector3f shift = hips_target - out.positions_world[static_cast<std::size_t>(hips_)];
  for (auto& p : out.positions_world) p += shift;
}

void Retargeter::aim_eyes(const Eigen::Vector3f& target, RetargetOutput& out) const {
  for (int e : {left_eye_, right_eye_}) {
    if (e < 0) continue;
    const auto u = static_cast<std::size_t>(e);
    const Eigen::Vector3f forward = out.rotations_world[u] * (bind_rotation_[u].conjugate() * Eigen::Vector3f::UnitZ());
    const Eigen::Vector3f to = target - out.positions_world[u];
    if (to.norm() < 1e-3f) continue;
    Eigen::Quaternionf turn = Eigen::Quaternionf::FromTwoVectors(forward, to.normalized());
    const Eigen::AngleAxisf aa(turn);
    if (aa.angle() > kEyeMaxTurnRad) turn = Eigen::Quaternionf(Eigen::AngleAxisf(kEyeMaxTurnRad, aa.axis()));
    out.rotations_world[u] = (turn * out.rotations_world[u]).normalized();
  }
}

void Retargeter::fit_fingertip(RetargetOutput& out) {
  const int root = chain_.joints[0];
  const int parent = parents_[static_cast<std::size_t>(root)];
  planner::ArmIkJob job;
  job.skeleton = &skeleton_;
  job.chain = &chain_;
  job.chain_parent_position_m = out.positions_world[static_cast<std::size_t>(parent)];
  job.chain_parent_rotation = out.rotations_world[static_cast<std::size_t>(parent)];
  job.target_m = out.fingertip_target_world;
  job.weight = 1.0f;
  job.wall_min_z_m = std::min(0.0f, out.fingertip_target_world.z());
  job.local_rotations = local_;
  if (!job.run()) return;
  forward_kinematics(out);
  // An arm shorter than the performer's may not reach a target the capture reached with a
  // straight arm: the whole figure steps towards it (along the floor, at most kMaxStepM), and
  // the arm tries again, so the fingertip stays on the route.
  float stepped_m = 0;
  for (int attempt = 0; attempt < 3; ++attempt) {
    Eigen::Vector3f miss = out.fingertip_target_world - out.positions_world[static_cast<std::size_t>(chain_.fingertip)];
    miss.y() = 0;
    if (miss.norm() < kReachSlackM || stepped_m >= kMaxStepM) return;
    if (miss.norm() > kMaxStepM - stepped_m) miss *= (kMaxStepM - stepped_m) / miss.norm();
    stepped_m += miss.norm();
    for (auto& p : out.positions_world) p += miss;
    job.chain_parent_position_m = out.positions_world[static_cast<std::size_t>(parent)];
    if (!job.run()) return;
    forward_kinematics(out);
  }
}

void Retargeter::run(const RetargetInput& in, RetargetOutput& out) {
  solve_rotations(in, out);
  forward_kinematics(out);
  out.fingertip_target_world = in.capture_positions_world[static_cast<std::size_t>(capture_fingertip_)];
  if (has_chain_ && in.fit_fingertip) fit_fingertip(out);
  if (in.gaze_target_world) aim_eyes(*in.gaze_target_world, out);
  if (has_chain_) {
    out.fingertip_world = out.positions_world[static_cast<std::size_t>(chain_.fingertip)];
    out.fingertip_error_m = (out.fingertip_world - out.fingertip_target_world).norm();
  }
}

}  // namespace kiosk::character
