#include "planner/arm_ik.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace kiosk::planner {
namespace {

constexpr int kMaxDofs = 12;
constexpr int kMaxRows = 3 + kMaxArmJoints;  // the fingertip, plus one wall row per joint
constexpr float kWallMarginM = 0.01f;        // joints closer to the wall than this are held back
constexpr float kMaxStepM = 0.06f;           // largest fingertip move asked of one iteration
using Jacobian = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxRows, kMaxDofs>;
using Task = Eigen::Matrix<float, Eigen::Dynamic, 1, 0, kMaxRows, 1>;
using RowSquare = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxRows, kMaxRows>;
using Vector = Eigen::Matrix<float, Eigen::Dynamic, 1, 0, kMaxDofs, 1>;

struct Dof {
  int link = 0;                                     // index in the chain
  Eigen::Vector3f axis = Eigen::Vector3f::UnitX();  // model space, unit
  float stiffness = 1;
  float max_abs_rad = 0;  // limit on the accumulated deviation; 0 = elbow rule
  bool elbow = false;
};

struct DofSet {
  Dof dofs[kMaxDofs];
  int count = 0;
  void add(const Dof& d) {
    if (count < kMaxDofs) dofs[count++] = d;
  }
};

Eigen::Vector3f any_perpendicular(const Eigen::Vector3f& v) {
  Eigen::Vector3f p = v.cross(Eigen::Vector3f::UnitY());
  if (p.squaredNorm() < 1e-8f) p = v.cross(Eigen::Vector3f::UnitX());
  return p.normalized();
}

// Two axes across a bone: swinging it, not twisting it. They are chosen in the joint's own frame
// (where the bone does not move) and carried into model space by the joint's rotation, so they
// turn with the limb and never flip from one tick to the next.
void add_swing(DofSet& set, int link, const Eigen::Vector3f& bone_local, const Eigen::Quaternionf& joint_rotation,
               float stiffness, float max_abs) {
  if (bone_local.squaredNorm() < 1e-10f) return;
  Eigen::Vector3f a1 = any_perpendicular(bone_local);
  Eigen::Vector3f a2 = bone_local.normalized().cross(a1).normalized();
  set.add({link, joint_rotation * a1, stiffness, max_abs, false});
  set.add({link, joint_rotation * a2, stiffness, max_abs, false});
}

Eigen::Vector3f elbow_hinge_axis(const Eigen::Vector3f& upper, const Eigen::Vector3f& fore) {
  Eigen::Vector3f n = upper.cross(fore);
  if (n.squaredNorm() > 1e-8f * upper.squaredNorm() * fore.squaredNorm()) return n.normalized();
  return any_perpendicular(upper);  // straight arm: any hinge across it
}

DofSet build_dofs(const ArmChain& chain, std::span<const Eigen::Vector3f> pos, std::span<const Eigen::Quaternionf> rot,
                  const ArmIkSettings& s) {
  DofSet set;
  for (int k = 0; k < chain.count; ++k) {
    Eigen::Vector3f bone = pos[k + 1] - pos[k];
    Eigen::Vector3f bone_local = rot[k].conjugate() * bone;
    switch (chain.roles[k]) {
      case ArmRole::kClavicle:
        add_swing(set, k, bone_local, rot[k], s.stiffness_clavicle, s.max_clavicle_rad);
        break;
      case ArmRole::kShoulder:
        for (int a = 0; a < 3; ++a)
          set.add({k, Eigen::Vector3f::Unit(a), s.stiffness_shoulder, s.max_shoulder_rad, false});
        break;
      case ArmRole::kElbow:
        set.add({k, elbow_hinge_axis(pos[k] - pos[k - 1], bone), s.stiffness_elbow, 0, true});
        break;
      case ArmRole::kWrist: {
        // The hand runs from the wrist to the fingertip (rigid: the pointing finger is extended).
        add_swing(set, k, rot[k].conjugate() * (pos[chain.count] - pos[k]), rot[k], s.stiffness_wrist, s.max_wrist_rad);
        break;
      }
      case ArmRole::kFinger:
        break;
    }
  }
  return set;
}

float elbow_flexion_rad(const ArmChain& chain, std::span<const Eigen::Vector3f> pos) {
  int e = chain.shoulder_index + 1;
  Eigen::Vector3f upper = pos[e] - pos[e - 1];
  Eigen::Vector3f fore = pos[e + 1] - pos[e];
  return std::atan2(upper.cross(fore).norm(), upper.dot(fore));
}

// Keeps each DOF's accumulated deviation inside its limit, and the elbow's flexion in range.
void clamp_step(const DofSet& set, const ArmIkSettings& s, float flexion, std::span<const float> theta, Vector& step) {
  for (int i = 0; i < set.count; ++i) {
    const Dof& d = set.dofs[i];
    if (d.elbow) {
      float next = std::clamp(flexion + step[i], s.elbow_min_flexion_rad, s.elbow_max_flexion_rad);
      step[i] = next - flexion;
    } else {
      step[i] = std::clamp(theta[i] + step[i], -d.max_abs_rad, d.max_abs_rad) - theta[i];
    }
  }
}

// Applies model-space rotation steps to the chain's local rotations: joint k's local rotation
// becomes P⁻¹·D·P·L, P being its parent's model rotation before the step.
void apply_step(const ArmChain& chain, const DofSet& set, const Vector& step,
                std::span<const Eigen::Quaternionf> parent_rotations, std::span<Eigen::Quaternionf> local) {
  for (int k = 0; k < chain.count; ++k) {
    Eigen::Quaternionf delta = Eigen::Quaternionf::Identity();
    bool moved = false;
    for (int i = 0; i < set.count; ++i)
      if (set.dofs[i].link == k && step[i] != 0.0f) {
        delta = Eigen::Quaternionf(Eigen::AngleAxisf(step[i], set.dofs[i].axis)) * delta;
        moved = true;
      }
    if (!moved) continue;
    const Eigen::Quaternionf& parent = parent_rotations[k];
    Eigen::Quaternionf& l = local[chain.joints[k]];
    l = (parent.conjugate() * delta * parent * l).normalized();
  }
}

}  // namespace

void arm_chain_positions(const Skeleton& skeleton, const ArmChain& chain, const Eigen::Vector3f& parent_position,
                         const Eigen::Quaternionf& parent_rotation, std::span<const Eigen::Quaternionf> local_rotations,
                         std::span<Eigen::Vector3f> out_positions, std::span<Eigen::Quaternionf> out_rotations) {
  Eigen::Vector3f p = parent_position;
  Eigen::Quaternionf r = parent_rotation;
  for (int k = 0; k < chain.count; ++k) {
    int j = chain.joints[k];
    p = p + r * skeleton.rest_offsets[j];
    r = r * local_rotations[j];
    out_positions[k] = p;
    out_rotations[k] = r;
  }
  out_positions[chain.count] = p + r * skeleton.rest_offsets[chain.fingertip];
  out_rotations[chain.count] = r;
}

bool ArmIkJob::validate() const {
  if (skeleton == nullptr || chain == nullptr || chain->count < 3 || chain->count > kMaxArmJoints) return false;
  if (static_cast<int>(local_rotations.size()) < skeleton->joint_count()) return false;
  return target_m.allFinite() && std::isfinite(weight) && chain_parent_position_m.allFinite();
}

bool ArmIkJob::run() {
  if (!validate()) return false;
  Eigen::Vector3f pos[kMaxArmJoints + 1];
  Eigen::Quaternionf rot[kMaxArmJoints + 1];
  Eigen::Quaternionf parent_rot[kMaxArmJoints];
  float theta[kMaxDofs] = {};
  auto fk = [&] {
    arm_chain_positions(*skeleton, *chain, chain_parent_position_m, chain_parent_rotation, local_rotations, pos, rot);
    parent_rot[0] = chain_parent_rotation;
    for (int k = 1; k < chain->count; ++k) parent_rot[k] = rot[k - 1];
  };
  fk();
  const float mu = settings.pull_to_capture;
  const float lambda2 = settings.damping * settings.damping;
  // One damped least-squares step of the fingertip toward `goal`; false once it is there.
  auto step_toward = [&](const Eigen::Vector3f& goal, bool pull_back) {
    Eigen::Vector3f tip = pos[chain->count];
    Eigen::Vector3f e = goal - tip;
    bool arm_clear = true;
    for (int k = 1; k < chain->count; ++k) arm_clear = arm_clear && pos[k].z() >= wall_min_z_m;
    if (e.norm() < settings.tolerance_m && arm_clear) return false;
    DofSet set = build_dofs(*chain, std::span<const Eigen::Vector3f>(pos, chain->count + 1),
                            std::span<const Eigen::Quaternionf>(rot, chain->count + 1), settings);
    // Rows: the fingertip's 3-D error, then for every arm joint that comes near the wall the
    // push back out of it (the hand never passes through the map to reach a point on it).
    int wall_rows = 0;
    int wall_joint[kMaxArmJoints];
    for (int k = 1; k < chain->count; ++k)
      if (pos[k].z() < wall_min_z_m + kWallMarginM) wall_joint[wall_rows++] = k;
    Jacobian J = Jacobian::Zero(3 + wall_rows, set.count);
    Task err(3 + wall_rows);
    // Clamped error (Buss & Kim): a far target is approached in steps of at most this, so the
    // linearisation holds and a straight arm does not fling the hand past it.
    err.head<3>() = e.norm() > kMaxStepM ? Eigen::Vector3f(e * (kMaxStepM / e.norm())) : e;
    Vector stiff(set.count), th(set.count);
    for (int i = 0; i < set.count; ++i) {
      const Dof& d = set.dofs[i];
      J.block<3, 1>(0, i) = d.axis.cross(tip - pos[d.link]);
      for (int r = 0; r < wall_rows; ++r)
        if (d.link < wall_joint[r]) J(3 + r, i) = d.axis.cross(pos[wall_joint[r]] - pos[d.link]).z();
      stiff[i] = d.stiffness;
      th[i] = theta[i];
    }
    // Inside the margin a joint may not move closer (error 0); behind the wall it is pushed out.
    for (int r = 0; r < wall_rows; ++r) err[3 + r] = std::max(0.0f, wall_min_z_m - pos[wall_joint[r]].z());
    // Weighted damped pseudo-inverse: J⁺ = W⁻¹Jᵀ(J W⁻¹ Jᵀ + λ²I)⁻¹, W = stiffness. The pull back
    // toward the captured pose acts only in the null space of the tasks, so it never costs
    // accuracy.
    Vector inv_stiff = stiff.cwiseInverse();
    RowSquare JWJt = J * inv_stiff.asDiagonal() * J.transpose();
    JWJt.diagonal().array() += lambda2;
    Jacobian pinv_t = JWJt.ldlt().solve(J * inv_stiff.asDiagonal());  // (J⁺)ᵀ
    Vector step = pinv_t.transpose() * err;
    // The damped projector leaks a little of the pull into the task, so the last iterations
    // reach without it.
    Vector pull = -(pull_back ? mu : 0.0f) * th;
    step += pull - pinv_t.transpose() * (J * pull);
    clamp_step(set, settings, elbow_flexion_rad(*chain, std::span<const Eigen::Vector3f>(pos, chain->count + 1)),
               std::span<const float>(theta, set.count), step);
    apply_step(*chain, set, step, std::span<const Eigen::Quaternionf>(parent_rot, chain->count), local_rotations);
    for (int i = 0; i < set.count; ++i) theta[i] += step[i];
    fk();
    return true;
  };
  const Eigen::Vector3f captured = pos[chain->count];
  float w = std::clamp(weight, 0.0f, 1.0f);
  goal_m = captured + w * (target_m - captured);
  goal_m.z() = std::max(goal_m.z(), wall_min_z_m);

  // Aim a tolerance in front of the wall so a converged fingertip is never behind it.
  Eigen::Vector3f aim = goal_m;
  aim.z() = std::max(aim.z(), wall_min_z_m + settings.tolerance_m);
  for (int it = 0; it < settings.iterations; ++it)
    if (!step_toward(aim, it < settings.iterations / 2)) break;
  // Guard: an unconverged solve may still end behind the wall; push straight out of it.
  for (int it = 0; it < 4 && pos[chain->count].z() < wall_min_z_m; ++it) {
    Eigen::Vector3f out = pos[chain->count];
    out.z() = wall_min_z_m + 2 * settings.tolerance_m;
    step_toward(out, false);
  }
  fingertip_m = pos[chain->count];
  error_m = (fingertip_m - goal_m).norm();
  reached = error_m < 0.002f;
  return true;
}

}  // namespace kiosk::planner
