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

// A step of the pose between jumps (an IK that switched solutions) carried into the offset:
// the output stays where it was on that tick, then settles on the new pose without a jump.
TEST(Inertializer, CarriedStepKeepsTheOutputAndDecaysToTheNewPose) {
  Inertializer in;
  in.reset(1);
  in.set_halflife(0.08f);
  const float dt = 1.0f / 30;
  Eigen::Quaternionf before(Eigen::AngleAxisf(0.2f, Eigen::Vector3f::UnitX()));
  Eigen::Quaternionf after = Eigen::Quaternionf(Eigen::AngleAxisf(0.7f, Eigen::Vector3f::UnitZ())) * before;
  in.carry_step(0, after * before.conjugate());
  EXPECT_TRUE(in.active());
  Eigen::Vector3f root = Eigen::Vector3f::Zero();
  std::vector<Eigen::Quaternionf> out{after};
  in.apply(0.0f, root, out);
  EXPECT_TRUE(out[0].isApprox(before, 1e-5f)) << "the tick of the step shows the pose before it";
  Eigen::Quaternionf last = out[0];
  float fastest = 0;
  for (int tick = 0; tick < 30; ++tick) {
    out = {after};
    in.apply(dt, root, out);
    fastest = std::max(fastest, Eigen::AngleAxisf(out[0] * last.conjugate()).angle() / dt);
    last = out[0];
  }
  EXPECT_LT(Eigen::AngleAxisf(out[0] * after.conjugate()).angle(), 0.01f) << "settled on the new pose";
  // A 0.7 rad offset decaying at a 0.08 s halflife peaks near 2·ln2/e · 0.7 / 0.08 = 4.5 rad/s,
  // where the step itself would have been 21 rad/s in one tick.
  EXPECT_LT(fastest, 5.0f);
}

}  // namespace
}  // namespace kiosk::planner
