// Transition blending by inertialisation: when playback jumps from one frame of the motion graph
// to another, the difference between where the pose was going and where the new frame is
// (per-joint rotation and root position, with their velocities) becomes an offset that decays
// to zero, critically damped. Chosen over Kovar's linear blend because it needs only the current
// and the new pose (no look-ahead of both clips), keeps velocity continuous at the jump, and
// costs a few quaternion operations per joint per tick.
//
// Buffers are sized once by reset(joint_count); begin() and apply() never allocate.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <span>
#include <vector>

namespace kiosk::planner {

// Rotation vector (axis × angle) of a quaternion, taking the short way round.
Eigen::Vector3f quat_to_rotation_vector(const Eigen::Quaternionf& q);
Eigen::Quaternionf rotation_vector_to_quat(const Eigen::Vector3f& v);

// A pose and its velocity: root position (m) and velocity (m/s), local rotations and angular
// velocities (rad/s, as rotation vectors in each joint's parent frame).
struct PoseState {
  Eigen::Vector3f root_position = Eigen::Vector3f::Zero();
  Eigen::Vector3f root_velocity = Eigen::Vector3f::Zero();
  std::span<const Eigen::Quaternionf> rotations;
  std::span<const Eigen::Vector3f> angular_velocities;
};

class Inertializer {
 public:
  void reset(int joint_count);
  void set_halflife(float halflife_s) { halflife_s_ = halflife_s; }
  // A joint with a large offset decays more slowly: its halflife is at least the one that keeps
  // its offset's own angular speed at or below `max_speed_rad_s` (a decaying offset x0 peaks at
  // 2·ln2/e · x0 / halflife), up to `max_halflife_s`. The root keeps the set halflife, so the
  // feet do not slide. A max_speed_rad_s of 0 turns this off; so does keep_halflife(joint)
  // for one joint.
  void set_speed_limit(float max_speed_rad_s, float max_halflife_s) {
    max_speed_rad_s_ = max_speed_rad_s;
    max_halflife_s_ = max_halflife_s;
  }
  void keep_halflife(int joint) { speed_limited_[static_cast<std::size_t>(joint)] = false; }

  // At a jump: `source` is where the output was (pose and velocity), `destination` the new
  // frame. Offsets accumulate with any transition still decaying.
  void begin(const PoseState& source, const PoseState& destination);

  // Between jumps, before apply(): joint `joint`'s pose (what the offsets are added to) stepped
  // by `step` (pose_now · pose_before⁻¹, in its parent frame) where the motion did not (an IK
  // that switched solutions); the step goes into the joint's offset, so the output carries on
  // from where it was and decays to the new pose as after a transition. The joint's
  // angular-velocity offset is kept.
  void carry_step(int joint, const Eigen::Quaternionf& step);

  bool active() const { return active_; }
  // Advances the offsets by dt and adds them to the destination's pose, in place.
  void apply(float dt_s, Eigen::Vector3f& root_position, std::span<Eigen::Quaternionf> rotations);

 private:
  float joint_halflife(const Eigen::Vector3f& offset) const;

  float halflife_s_ = 0.1f;
  float max_speed_rad_s_ = 0;
  float max_halflife_s_ = 0;
  bool active_ = false;
  Eigen::Vector3f root_offset_ = Eigen::Vector3f::Zero();
  Eigen::Vector3f root_velocity_offset_ = Eigen::Vector3f::Zero();
  std::vector<Eigen::Vector3f> rotation_offsets_;  // rotation vectors
  std::vector<Eigen::Vector3f> angular_velocity_offsets_;
  std::vector<float> joint_halflives_s_;  // per joint, set by begin()
  std::vector<bool> speed_limited_;
};

}  // namespace kiosk::planner
