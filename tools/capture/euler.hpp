// Euler angles in BVH's convention: a rotation order names three distinct axes, and the
// rotation is the product of the axis rotations in that order, e.g. "ZXY" => Rz * Rx * Ry
// (the order of the CHANNELS line). Angles are in degrees, as in BVH files.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <string_view>

namespace kiosk::capture {

// axes[0..2]: 0 = X, 1 = Y, 2 = Z, all distinct.
struct RotationOrder {
  std::array<int, 3> axes{2, 0, 1};
};

// "ZXY" (any case) -> RotationOrder; nothing for anything that is not a permutation of XYZ.
std::optional<RotationOrder> parse_rotation_order(std::string_view text);

// R = R_axes[0](angles[0]) * R_axes[1](angles[1]) * R_axes[2](angles[2]), degrees.
Eigen::Quaterniond euler_to_quaternion(const RotationOrder& order, const Eigen::Vector3d& degrees);

// The inverse: angles (degrees, in the order's order) whose product is `q`. The middle angle is
// in [-90, 90]; at gimbal lock (middle angle ±90) the last angle is set to 0.
Eigen::Vector3d quaternion_to_euler(const RotationOrder& order, const Eigen::Quaterniond& q);

}  // namespace kiosk::capture
