#include "planner/chest_facing.hpp"

#include <algorithm>
#include <cmath>

namespace kiosk::planner {

int find_chest_joint(const Skeleton& s) {
  for (const char* name : {"Head", "head", "HEAD"})
    if (auto head = s.find(name)) {
      int neck = s.parents[*head];
      return neck > 0 ? s.parents[neck] : neck;
    }
  return -1;
}

Eigen::Vector3f rest_forward_local(const motion::MotionDatabase& db, int joint) {
  const Skeleton& s = db.skeleton();
  const std::size_t n = static_cast<std::size_t>(s.joint_count());
  std::vector<Eigen::Quaternionf> scratch(n), rotations(n), identity(n, Eigen::Quaternionf::Identity());
  std::vector<Eigen::Vector3f> positions(n);
  Eigen::Vector3f sum = Eigen::Vector3f::Zero();
  const std::uint32_t step = std::max<std::uint32_t>(1, db.frame_count() / 400);
  for (std::uint32_t f = 0; f < db.frame_count(); f += step) {
    db.decode_model_pose(f, scratch, positions, rotations);
    const float yaw = db.guide_facing_rad()[f];
    sum += rotations[0].conjugate() * Eigen::Vector3f(std::sin(yaw), 0, std::cos(yaw));
  }
  const Eigen::Vector3f root_forward = sum.norm() > 1e-6f ? sum.normalized() : Eigen::Vector3f::UnitZ();
  local_to_model(s, PoseView{Eigen::Vector3f::Zero(), identity}, positions, rotations);
  return (rotations[static_cast<std::size_t>(joint)].conjugate() * rotations[0] * root_forward).normalized();
}

ChestFacing::ChestFacing(const motion::MotionDatabase& db, std::span<const std::uint32_t> frames) {
  const int chest = find_chest_joint(db.skeleton());
  if (chest < 0 || frames.empty()) return;
  const std::size_t n = static_cast<std::size_t>(db.joint_count());
  std::vector<Eigen::Quaternionf> scratch(n), rotations(n);
  std::vector<Eigen::Vector3f> positions(n);
  const Eigen::Vector3f forward_local = rest_forward_local(db, chest);
  for (std::uint32_t frame : frames) {
    db.decode_model_pose(frame, scratch, positions, rotations);
    chest_xz_.emplace_back(positions[chest].x(), positions[chest].z());
    const Eigen::Vector3f f = rotations[chest] * forward_local;
    const Eigen::Vector2f xz(f.x(), f.z());
    forward_xz_.push_back(xz.norm() > 1e-6f ? xz.normalized() : Eigen::Vector2f(0, 1));
  }
  frames_.assign(frames.begin(), frames.end());
}

float ChestFacing::angle_to(std::size_t i, const Eigen::Vector3f& target_world) const {
  const Eigen::Vector2f to = Eigen::Vector2f(target_world.x(), target_world.z()) - chest_xz_[i];
  if (!(to.norm() > 1e-6f)) return 0.0f;
  const Eigen::Vector2f d = to.normalized();
  const float cross = forward_xz_[i].x() * d.y() - forward_xz_[i].y() * d.x();
  return std::abs(std::atan2(cross, forward_xz_[i].dot(d)));
}

}  // namespace kiosk::planner
