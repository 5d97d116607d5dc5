// Euler angles: BVH's product order and the decomposition, for all six orders.
#include "capture/euler.hpp"

#include <gtest/gtest.h>

#include <random>

namespace kiosk::capture {
namespace {

const char* const kOrders[] = {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"};

bool same_rotation(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b, double tol = 1e-9) {
  return std::abs(std::abs(a.dot(b)) - 1.0) < tol;
}

TEST(Euler, ParsesPermutationsOnly) {
  EXPECT_TRUE(parse_rotation_order("zxy"));
  EXPECT_EQ(parse_rotation_order("ZXY")->axes, (std::array<int, 3>{2, 0, 1}));
  EXPECT_FALSE(parse_rotation_order("ZZY"));
  EXPECT_FALSE(parse_rotation_order("XY"));
  EXPECT_FALSE(parse_rotation_order("XYW"));
}

TEST(Euler, ProductIsInChannelOrder) {
  // Zrotation 90 then Xrotation 90: Rz * Rx maps x -> y and z -> Rz(-y) = x.
  const Eigen::Quaterniond q = euler_to_quaternion(*parse_rotation_order("ZXY"), Eigen::Vector3d(90, 90, 0));
  EXPECT_TRUE((q * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY(), 1e-12));
  EXPECT_TRUE((q * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d::UnitX(), 1e-12));
}

TEST(Euler, DecompositionRoundTripsForEveryOrder) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-180, 180);
  for (const char* name : kOrders) {
    const RotationOrder order = *parse_rotation_order(name);
    for (int i = 0; i < 200; ++i) {
      const Eigen::Vector3d in(angle(rng), angle(rng) / 2, angle(rng));
      const Eigen::Quaterniond q = euler_to_quaternion(order, in);
      const Eigen::Vector3d out = quaternion_to_euler(order, q);
      EXPECT_TRUE(same_rotation(euler_to_quaternion(order, out), q)) << name << " " << in.transpose();
      EXPECT_NEAR(out[0], in[0], 1e-6) << name;
      EXPECT_NEAR(out[1], in[1], 1e-6) << name;
    }
  }
}

TEST(Euler, GimbalLockStillGivesTheSameRotation) {
  for (const char* name : kOrders) {
    const RotationOrder order = *parse_rotation_order(name);
    for (double middle : {90.0, -90.0}) {
      const Eigen::Quaterniond q = euler_to_quaternion(order, Eigen::Vector3d(30, middle, 40));
      const Eigen::Vector3d out = quaternion_to_euler(order, q);
      EXPECT_TRUE(same_rotation(euler_to_quaternion(order, out), q, 1e-7)) << name << " " << middle;
    }
  }
}

}  // namespace
}  // namespace kiosk::capture
