// Rotation quantisation: measured error under the target, smaller with a tighter tolerance.
#include <gtest/gtest.h>

#include "mgc/quantise.hpp"
#include "tiny_set.hpp"

namespace kiosk::mgc {
namespace {

MotionSet random_set() {
  static Clip clip;
  clip = testing::arm_clip(testing::random_frames(500, 7));
  MotionSet set = testing::empty_set();
  testing::add_take(set, "r", clip);
  return set;
}

TEST(Quantise, MeasuredFingertipErrorStaysUnderTheTarget) {
  const MotionSet set = random_set();
  for (double target_m : {0.002, 0.001, 0.0002}) {
    QuantiseOptions o;
    o.max_fingertip_error_m = target_m;
    const PackedFrames p = quantise(set, o);
    EXPECT_LE(p.max_fingertip_error_m, target_m);
    EXPECT_GT(p.frame_bits, 0u);
  }
}

TEST(Quantise, ErrorIsBoundedByTheLeverTolerance) {
  // Per joint the angle error is about one step = tolerance / lever, so each joint moves the
  // fingertip by about the tolerance: three rotating joints stay within a few tolerances.
  const MotionSet set = random_set();
  for (double tol : {1e-3, 1e-4}) {
    const PackedFrames p = pack_frames(set, tol, QuantiseOptions{});
    EXPECT_LE(p.max_fingertip_error_m, 3 * 2 * tol) << tol;
    EXPECT_LE(p.max_joint_error_m, 3 * 2 * tol) << tol;
  }
}

TEST(Quantise, ConstantJointsCostNoBits) {
  const MotionSet set = random_set();
  const PackedFrames p = pack_frames(set, 1e-4, QuantiseOptions{});
  // Root rotation and the end site never move.
  EXPECT_EQ(p.joints[0].component_bits[0] + p.joints[0].component_bits[1] + p.joints[0].component_bits[2], 0);
  EXPECT_EQ(p.joints[0].index_bits, 0);
  EXPECT_EQ(p.joints[3].component_bits[0] + p.joints[3].component_bits[1] + p.joints[3].component_bits[2], 0);
}

TEST(Quantise, LeverArmsFollowTheChain) {
  const auto lever = lever_arms_m(testing::arm_skeleton());
  EXPECT_NEAR(lever[0], 1.4 + 0.3 + 0.35, 1e-6);
  EXPECT_NEAR(lever[2], 0.35, 1e-6);
  EXPECT_EQ(lever[3], 0.0);
}

}  // namespace
}  // namespace kiosk::mgc
