#include "planner/inertializer.hpp"

#include <algorithm>
#include <cmath>

#include "planner/damper.hpp"

namespace kiosk::planner {

Eigen::Vector3f quat_to_rotation_vector(const Eigen::Quaternionf& q_in) {
  Eigen::Quaternionf q = q_in.w() < 0 ? Eigen::Quaternionf(-q_in.coeffs()) : q_in;
  float s = q.vec().norm();
  if (s < 1e-7f) return 2.0f * q.vec();
  float angle = 2.0f * std::atan2(s, q.w());
  return q.vec() * (angle / s);
}

Eigen::Quaternionf rotation_vector_to_quat(const Eigen::Vector3f& v) {
  float angle = v.norm();
  if (angle < 1e-7f) return Eigen::Quaternionf(1, v.x() / 2, v.y() / 2, v.z() / 2).normalized();
  return Eigen::Quaternionf(Eigen::AngleAxisf(angle, v / angle));
}

void Inertializer::reset(int joint_count) {
  rotation_offsets_.assign(static_cast<std::size_t>(joint_count), Eigen::Vector3f::Zero());
  angular_velocity_offsets_.assign(static_cast<std::size_t>(joint_count), Eigen::Vector3f::Zero());
  joint_halflives_s_.assign(static_cast<std::size_t>(joint_count), halflife_s_);
  speed_limited_.assign(static_cast<std::size_t>(joint_count), true);
  root_offset_.setZero();
  root_velocity_offset_.setZero();
  active_ = false;
}

float Inertializer::joint_halflife(const Eigen::Vector3f& offset) const {
  if (max_speed_rad_s_ <= 0) return halflife_s_;
  constexpr float kPeakSpeedPerOffset = 2.0f * 0.69314718f / 2.7182818f;
  float slow_enough_s = kPeakSpeedPerOffset * offset.norm() / max_speed_rad_s_;
  return std::clamp(slow_enough_s, halflife_s_, std::max(halflife_s_, max_halflife_s_));
}

void Inertializer::begin(const PoseState& source, const PoseState& destination) {
  // The source already carries the offsets still decaying, so they are simply replaced.
  root_offset_ = source.root_position - destination.root_position;
  root_velocity_offset_ = source.root_velocity - destination.root_velocity;
  for (std::size_t j = 0; j < rotation_offsets_.size(); ++j) {
    rotation_offsets_[j] = quat_to_rotation_vector(source.rotations[j] * destination.rotations[j].conjugate());
    joint_halflives_s_[j] = speed_limited_[j] ? joint_halflife(rotation_offsets_[j]) : halflife_s_;
    angular_velocity_offsets_[j] = source.angular_velocities[j] - destination.angular_velocities[j];
  }
  active_ = true;
}

void Inertializer::carry_step(int joint, const Eigen::Quaternionf& step) {
  std::size_t j = static_cast<std::size_t>(joint);
  // The output offset·pose_now equals the old offset·pose_before once the offset is
  // offset·step⁻¹ (pose_before = step⁻¹·pose_now).
  rotation_offsets_[j] = quat_to_rotation_vector(rotation_vector_to_quat(rotation_offsets_[j]) * step.conjugate());
  joint_halflives_s_[j] =
      speed_limited_[j] ? std::max(joint_halflives_s_[j], joint_halflife(rotation_offsets_[j])) : halflife_s_;
  active_ = true;
}

void Inertializer::apply(float dt_s, Eigen::Vector3f& root_position, std::span<Eigen::Quaternionf> rotations) {
  if (!active_) return;
  decay_critical(root_offset_, root_velocity_offset_, halflife_s_, dt_s);
  root_position += root_offset_;
  float largest = root_offset_.norm();
  for (std::size_t j = 0; j < rotation_offsets_.size(); ++j) {
    decay_critical(rotation_offsets_[j], angular_velocity_offsets_[j], joint_halflives_s_[j], dt_s);
    rotations[j] = (rotation_vector_to_quat(rotation_offsets_[j]) * rotations[j]).normalized();
    largest = std::max(largest, rotation_offsets_[j].norm());
  }
  if (largest < 1e-5f) active_ = false;
}

}  // namespace kiosk::planner
