#include "planner/gaze.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "planner/chest_facing.hpp"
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
  forward_local_ = rest_forward_local(db, head_);
  trunk_.clear();
  for (int j = chest_; j > 0; j = s.parents[j]) trunk_.insert(trunk_.begin(), j);
  if (chest_ > 0) chest_forward_local_ = rest_forward_local(db, chest_);
}

bool Gaze::turn_trunk(const Eigen::Vector3f& target_world, float dt_s, std::span<Eigen::Quaternionf> local,
                      std::span<const Eigen::Vector3f> model_positions,
                      std::span<const Eigen::Quaternionf> model_rotations, bool at_visitor) {
  if (trunk_.empty() || !(settings_.trunk_max_rad > 0)) return false;
  float wanted = 0;
  if (at_visitor) {
    const Eigen::Vector3f f = model_rotations[chest_] * chest_forward_local_;
    const Eigen::Vector3f to = target_world - model_positions[chest_];
    // Signed yaw about +y from the chest's forward to the target (atan2(x, z) convention).
    const float yaw = std::remainder(std::atan2(to.x(), to.z()) - std::atan2(f.x(), f.z()), 2.0f * float(M_PI));
    if (std::isfinite(yaw)) wanted = std::clamp(yaw, -settings_.trunk_max_rad, settings_.trunk_max_rad);
  }
  const float step = settings_.trunk_speed_rad_s * dt_s;
  trunk_yaw_ += std::clamp(wanted - trunk_yaw_, -step, step);
  if (trunk_yaw_ == 0.0f) return false;
  // Each joint turns by its share about the world's vertical; the turns above it (about the same
  // axis, so they commute) have turned its parent by `above`.
  const float share = trunk_yaw_ / static_cast<float>(trunk_.size());
  const Eigen::Quaternionf d(Eigen::AngleAxisf(share, Eigen::Vector3f::UnitY()));
  float above = 0;
  for (int j : trunk_) {
    const Eigen::Quaternionf parent =
        Eigen::AngleAxisf(above, Eigen::Vector3f::UnitY()) * model_rotations[j] * local[j].conjugate();
    local[j] = (parent.conjugate() * d * parent * local[j]).normalized();
    above += share;
  }
  return true;
}

// Shrinks the turn until the head, turned, is within the cone around its rest pose on the chest
// (the rest pose of a capture skeleton stands upright, head straight).
Eigen::Quaternionf Gaze::limit_to_neck_range(const Eigen::Quaternionf& turn, const Eigen::Quaternionf& head_world,
                                             const Eigen::Quaternionf& chest_world) const {
  // A captured head already beyond the range (the performer turns it up to 63° to look at the
  // board beside it) may still turn back toward it: the limit is then where it is. (With the
  // plain limit no turn at all passed, and the gaze froze on the board.)
  const float captured = Eigen::AngleAxisf(chest_world.conjugate() * head_world).angle();
  const float limit = std::max(settings_.max_angle_rad, captured);
  auto beyond = [&](const Eigen::Quaternionf& t) {
    Eigen::Quaternionf rel = chest_world.conjugate() * (t * head_world);
    return Eigen::AngleAxisf(rel).angle() > limit;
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
                 bool jumped, bool at_visitor) {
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
  const float goal = at_visitor ? settings_.visitor_weight : settings_.weight;
  weight_ += std::clamp(std::clamp(goal, 0.0f, 1.0f) - weight_, -rate, rate);

  Eigen::Vector3f to_target = point_ - model_positions[head_];
  if (to_target.norm() < 1e-3f) return;
  Eigen::Quaternionf head_world = model_rotations[head_];
  // The turn itself may be up to twice the range (a head turned to the board on one side looks
  // at a visitor on the other); the range on the chest limits where it ends.
  Eigen::Quaternionf wanted =
      limited_turn(face_forward(head_world), to_target.normalized(), 2.0f * settings_.max_angle_rad);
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
