#include "planner/gaze.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "planner/damper.hpp"
#include "planner/inertializer.hpp"

namespace kiosk::planner {
namespace {

int find_head(const Skeleton& s) {
  for (const char* name : {"Head", "head", "HEAD"})
    if (auto j = s.find(name)) return *j;
  return -1;
}

// Rotation taking direction a to b, limited to max_angle.
Eigen::Quaternionf limited_turn(const Eigen::Vector3f& a, const Eigen::Vector3f& b, float max_angle) {
  Eigen::Quaternionf q = Eigen::Quaternionf::FromTwoVectors(a, b);
  Eigen::AngleAxisf aa(q);
  if (aa.angle() > max_angle) aa.angle() = max_angle;
  return Eigen::Quaternionf(aa);
}

}  // namespace

void Gaze::init(const motion::MotionDatabase& db, GazeSettings settings) {
  settings_ = settings;
  const Skeleton& s = db.skeleton();
  head_ = find_head(s);
  if (head_ < 0) return;
  neck_ = s.parents[head_] > 0 ? s.parents[head_] : -1;
  chest_ = neck_ >= 0 ? s.parents[neck_] : s.parents[head_];
  // forward_local = mean over sampled frames of R_head⁻¹ · facing.
  std::vector<Eigen::Quaternionf> scratch(s.joint_count()), rot(s.joint_count());
  std::vector<Eigen::Vector3f> pos(s.joint_count());
  Eigen::Vector3f sum = Eigen::Vector3f::Zero();
  std::uint32_t step = std::max<std::uint32_t>(1, db.frame_count() / 200);
  for (std::uint32_t f = 0; f < db.frame_count(); f += step) {
    db.decode_model_pose(f, scratch, pos, rot);
    float yaw = db.guide_facing_rad()[f];
    sum += rot[head_].conjugate() * Eigen::Vector3f(std::sin(yaw), 0, std::cos(yaw));
  }
  if (sum.norm() > 1e-6f) forward_local_ = sum.normalized();
}

// Shrinks the turn until the head, turned, is within the cone around its rest pose on the chest
// (the rest pose of a capture skeleton stands upright, head straight).
Eigen::Quaternionf Gaze::limit_to_neck_range(const Eigen::Quaternionf& turn, const Eigen::Quaternionf& head_world,
                                             const Eigen::Quaternionf& chest_world) const {
  auto beyond = [&](const Eigen::Quaternionf& t) {
    Eigen::Quaternionf rel = chest_world.conjugate() * (t * head_world);
    return Eigen::AngleAxisf(rel).angle() > settings_.max_angle_rad;
  };
  if (!beyond(turn)) return turn;
  float lo = 0, hi = 1;  // bisect the share of the turn that stays in range
  for (int i = 0; i < 8; ++i) {
    float mid = 0.5f * (lo + hi);
    (beyond(Eigen::Quaternionf::Identity().slerp(mid, turn)) ? hi : lo) = mid;
  }
  return Eigen::Quaternionf::Identity().slerp(lo, turn);
}

bool Gaze::keep_head_in_range(std::span<Eigen::Quaternionf> local,
                              std::span<const Eigen::Quaternionf> model_rotations) const {
  if (head_ < 0) return false;
  Eigen::Quaternionf rel = model_rotations[chest_].conjugate() * model_rotations[head_];
  float angle = Eigen::AngleAxisf(rel).angle();
  if (angle <= settings_.max_angle_rad) return false;
  Eigen::Quaternionf head_world =
      model_rotations[chest_] * Eigen::Quaternionf::Identity().slerp(settings_.max_angle_rad / angle, rel);
  Eigen::Quaternionf parent_world = model_rotations[head_] * local[head_].conjugate();
  local[head_] = (parent_world.conjugate() * head_world).normalized();
  return true;
}

void Gaze::apply(const Eigen::Vector3f& target_world, float dt_s, std::span<Eigen::Quaternionf> local,
                 std::span<const Eigen::Vector3f> model_positions, std::span<const Eigen::Quaternionf> model_rotations,
                 bool jumped) {
  if (head_ < 0) return;
  if (!point_valid_) {
    point_ = target_world;
    point_valid_ = true;
  }
  // Spring the gaze point toward the target: decay the offset between them.
  Eigen::Vector3f offset = point_ - target_world;
  decay_critical(offset, point_velocity_, settings_.halflife_s, dt_s);
  point_ = target_world + offset;
  float rate = settings_.blend_rate_per_s * dt_s;
  weight_ += std::clamp(std::clamp(settings_.weight, 0.0f, 1.0f) - weight_, -rate, rate);

  Eigen::Vector3f to_target = point_ - model_positions[head_];
  if (to_target.norm() < 1e-3f) return;
  Eigen::Quaternionf head_world = model_rotations[head_];
  Eigen::Quaternionf wanted = limited_turn(face_forward(head_world), to_target.normalized(), settings_.max_angle_rad);
  wanted = Eigen::Quaternionf::Identity().slerp(weight_, wanted);
  wanted = limit_to_neck_range(wanted, head_world, model_rotations[chest_]);
  // The added turn follows what is wanted at a bounded angular speed.
  Eigen::Vector3f change = quat_to_rotation_vector(wanted) - applied_;
  float max_change = settings_.max_speed_rad_s * dt_s;
  if (!jumped && change.norm() > max_change) change *= max_change / change.norm();
  applied_ += change;
  Eigen::Quaternionf turn = limit_to_neck_range(rotation_vector_to_quat(applied_), head_world, model_rotations[chest_]);
  // World-space turn D at a joint with parent rotation P: local' = P⁻¹·D·P·local.
  if (neck_ >= 0) {
    Eigen::Quaternionf neck_turn = Eigen::Quaternionf::Identity().slerp(settings_.neck_share, turn);
    Eigen::Quaternionf p = model_rotations[neck_] * local[neck_].conjugate();
    local[neck_] = (p.conjugate() * neck_turn * p * local[neck_]).normalized();
    // The head's parent turned by neck_turn; the head takes the rest.
    Eigen::Quaternionf rest = turn * neck_turn.conjugate();
    Eigen::Quaternionf head_parent = neck_turn * model_rotations[neck_];
    local[head_] = (head_parent.conjugate() * rest * head_parent * local[head_]).normalized();
  } else {
    Eigen::Quaternionf p = model_rotations[head_] * local[head_].conjugate();
    local[head_] = (p.conjugate() * turn * p * local[head_]).normalized();
  }
}

}  // namespace kiosk::planner
