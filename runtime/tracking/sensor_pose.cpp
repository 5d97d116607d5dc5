#include "tracking/sensor_pose.hpp"

#include <cmath>
#include <numbers>

namespace kiosk::tracking {

SensorPose sensor_pose_from_mount(const Eigen::Vector3f& position_world_m, float pitch_down_deg, float yaw_deg) {
  const float pitch = pitch_down_deg * std::numbers::pi_v<float> / 180.0f;
  const float s = std::sin(pitch), c = std::cos(pitch);
  Eigen::Matrix3f level_to_world;  // columns: camera x, y, z in the world, before yaw
  level_to_world.col(0) = Eigen::Vector3f(-1, 0, 0);
  level_to_world.col(1) = Eigen::Vector3f(0, -c, -s);
  level_to_world.col(2) = Eigen::Vector3f(0, -s, c);
  const Eigen::Matrix3f yaw =
      Eigen::AngleAxisf(yaw_deg * std::numbers::pi_v<float> / 180.0f, Eigen::Vector3f::UnitY()).toRotationMatrix();
  SensorPose pose;
  pose.camera_to_world.linear() = yaw * level_to_world;
  pose.camera_to_world.translation() = position_world_m;
  return pose;
}

}  // namespace kiosk::tracking
