// Clip: pose() views and resampling (duration kept, linear root, slerp rotations).
#include "skeleton/clip.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace kiosk {
namespace {

using Eigen::AngleAxisf;
using Eigen::Quaternionf;
using Eigen::Vector3f;

// Two joints; the root moves along x at 1 m/s, the child turns about z at 90°/s.
Clip moving_clip(double fps, int frames) {
  Clip c;
  c.skeleton.names = {"root", "child"};
  c.skeleton.parents = {-1, 0};
  c.skeleton.rest_offsets = {Vector3f::Zero(), Vector3f(1, 0, 0)};
  c.skeleton.is_end_site = {false, false};
  c.fps = fps;
  for (int f = 0; f < frames; ++f) {
    const float t = static_cast<float>(f / fps);
    c.root_positions.emplace_back(t, 0, 0);
    c.local_rotations.push_back(Quaternionf::Identity());
    c.local_rotations.emplace_back(AngleAxisf(t * std::numbers::pi_v<float> / 2, Vector3f::UnitZ()));
  }
  return c;
}

TEST(Clip, PoseViewsTheFramesData) {
  const Clip c = moving_clip(10, 11);
  const PoseView p = c.pose(5);
  EXPECT_FLOAT_EQ(p.root_position.x(), 0.5f);
  ASSERT_EQ(p.local_rotations.size(), 2u);
  EXPECT_EQ(p.local_rotations.data(), &c.local_rotations[10]);
}

TEST(Clip, DurationIsIntervalsOverRate) {
  EXPECT_DOUBLE_EQ(moving_clip(120, 121).duration_s(), 1.0);
  EXPECT_DOUBLE_EQ(moving_clip(120, 1).duration_s(), 0.0);
}

TEST(Resample, From120To30KeepsDuration) {
  const Clip src = moving_clip(120, 241);  // 2 s
  const Clip dst = resample(src, 30);
  EXPECT_EQ(dst.frame_count(), 61);
  EXPECT_DOUBLE_EQ(dst.fps, 30);
  EXPECT_DOUBLE_EQ(dst.duration_s(), src.duration_s());
  EXPECT_EQ(dst.local_rotations.size(), 61u * 2);
  // Output frame 7 is source frame 28 exactly.
  EXPECT_NEAR(dst.root_positions[7].x(), src.root_positions[28].x(), 1e-6);
  EXPECT_TRUE(dst.local_rotations[7 * 2 + 1].isApprox(src.local_rotations[28 * 2 + 1], 1e-6f));
}

TEST(Resample, UpsamplingInterpolatesBetweenFrames) {
  const Clip src = moving_clip(10, 11);  // 1 s
  const Clip dst = resample(src, 40);
  ASSERT_EQ(dst.frame_count(), 41);
  // Output frame 1 (t = 0.025 s) lies a quarter of the way from source frame 0 to 1.
  EXPECT_NEAR(dst.root_positions[1].x(), 0.025f, 1e-6);
  const float angle = 2.0f * std::acos(std::min(1.0f, std::abs(dst.local_rotations[3].w())));
  EXPECT_NEAR(angle, 0.025f * std::numbers::pi_v<float> / 2, 1e-5);
}

TEST(Resample, SlerpTakesTheShortArcAcrossSignFlips) {
  Clip src = moving_clip(10, 2);
  src.local_rotations[3].coeffs() *= -1.0f;  // same rotation, opposite sign
  const Clip dst = resample(src, 20);
  ASSERT_EQ(dst.frame_count(), 3);
  const Quaternionf mid = dst.local_rotations[3];
  const Quaternionf expected(AngleAxisf(0.05f * std::numbers::pi_v<float> / 2, Vector3f::UnitZ()));
  EXPECT_NEAR(std::abs(mid.dot(expected)), 1.0f, 1e-6);
}

TEST(Resample, SingleFrameStaysSingle) {
  const Clip dst = resample(moving_clip(120, 1), 30);
  EXPECT_EQ(dst.frame_count(), 1);
}

TEST(Resample, DurationKeptWithinHalfAFrameWhenNotAMultiple) {
  const Clip src = moving_clip(120, 2752);  // 22.925 s, not a multiple of 1/30 s
  const Clip dst = resample(src, 30);
  EXPECT_LE(std::abs(dst.duration_s() - src.duration_s()), 0.5 / 30 + 1e-9);
  EXPECT_NEAR(dst.root_positions.back().x(), src.root_positions.back().x(), 1e-5);
}

}  // namespace
}  // namespace kiosk
