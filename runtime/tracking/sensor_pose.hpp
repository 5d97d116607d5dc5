// Where a depth camera hangs, from the three numbers a board config gives (position, pitch
// down, yaw), as the SensorPose of depth_image.hpp. With yaw 0 the camera looks out of the wall
// (+z world) tilted down by pitch_down_deg; positive yaw turns it toward +x. Camera x (right
// in the image) is then world -x: seen from the wall, the world x axis points to the left.
#pragma once

#include <Eigen/Core>

#include "tracking/depth_image.hpp"

namespace kiosk::tracking {

SensorPose sensor_pose_from_mount(const Eigen::Vector3f& position_world_m, float pitch_down_deg, float yaw_deg);

}  // namespace kiosk::tracking
