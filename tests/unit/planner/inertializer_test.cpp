// Inertialisation: a jump starts from the source pose, decays toward the destination without
// overshoot, and is gone after a few half-lives.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "planner/inertializer.hpp"

namespace kiosk::planner {
namespace {

TEST(RotationVector, RoundTripsAndTakesTheShortWay) {
  Eigen::Quaternionf q(Eigen::AngleAxisf(0.7f, Eigen::Vector3f(1, 2, 3).normalized()));
  EXPECT_TRUE(rotation_vector_to_quat(quat_to_rotation_vector(q)).isApprox(q, 1e-5f));
  Eigen::Quaternionf negated(-q.coeffs());
  EXPECT_NEAR(quat_to_rotation_vector(negated).norm(), 0.7f, 1e-5f);
}

TEST(Inertializer, StartsAtTheSourceAndSettlesOnTheDestination) {
  std::vector<Eigen::Quaternionf> src{Eigen::Quaternionf(Eigen::AngleAxisf(0.5f, Eigen::Vector3f::UnitY()))};
  std::vector<Eigen::Quaternionf> dst{Eigen::Quaternionf::Identity()};
  std::vector<Eigen::Vector3f> zero{Eigen::Vector3f::Zero()};
  Inertializer in;
  in.reset(1);
  in.set_halflife(0.1f);
  in.begin({Eigen::Vector3f(0.1f, 0, 0), Eigen::Vector3f::Zero(), src, zero},
           {Eigen::Vector3f::Zero(), Eigen::Vector3f::Zero(), dst, zero});

  Eigen::Vector3f root = Eigen::Vector3f::Zero();
  std::vector<Eigen::Quaternionf> out = dst;
  in.apply(0.0f, root, out);
  EXPECT_NEAR(root.x(), 0.1f, 1e-6f);
  EXPECT_TRUE(out[0].isApprox(src[0], 1e-5f));

  float previous = 0.1f;
  for (int tick = 0; tick < 30; ++tick) {
    root.setZero();
    out = dst;
    in.apply(1.0f / 30, root, out);
    EXPECT_LE(root.x(), previous + 1e-7f) << "monotone, no overshoot";
    EXPECT_GE(root.x(), -1e-6f);
    previous = root.x();
  }
  EXPECT_LT(previous, 0.001f);
  EXPECT_LT(Eigen::AngleAxisf(out[0]).angle(), 0.01f);
}

TEST(Inertializer, ALargeOffsetDecaysNoFasterThanTheSpeedLimitUnlessItsJointKeepsTheHalflife) {
  Eigen::Quaternionf big(Eigen::AngleAxisf(1.5f, Eigen::Vector3f::UnitX()));
  std::vector<Eigen::Quaternionf> src{big, big}, dst{Eigen::Quaternionf::Identity(), Eigen::Quaternionf::Identity()};
  std::vector<Eigen::Vector3f> zero{Eigen::Vector3f::Zero(), Eigen::Vector3f::Zero()};
  Inertializer in;
  in.reset(2);
  in.set_halflife(0.08f);
  in.set_speed_limit(3.0f, 0.4f);
  in.keep_halflife(1);
  in.begin({Eigen::Vector3f::Zero(), Eigen::Vector3f::Zero(), src, zero},
           {Eigen::Vector3f::Zero(), Eigen::Vector3f::Zero(), dst, zero});
  Eigen::Vector3f root = Eigen::Vector3f::Zero();
  float last[2] = {1.5f, 1.5f}, fastest[2] = {0, 0};
  const float dt = 1.0f / 30;
  for (int tick = 0; tick < 30; ++tick) {
    std::vector<Eigen::Quaternionf> out = dst;
    in.apply(dt, root, out);
    for (int j = 0; j < 2; ++j) {
      float angle = Eigen::AngleAxisf(out[j]).angle();
      fastest[j] = std::max(fastest[j], (last[j] - angle) / dt);
      last[j] = angle;
    }
  }
  EXPECT_LT(fastest[0], 3.0f * 1.1f) << "speed-limited joint";
  EXPECT_GT(fastest[1], 6.0f) << "the joint that keeps the 0.08 s halflife";
}

}  // namespace
}  // namespace kiosk::planner
