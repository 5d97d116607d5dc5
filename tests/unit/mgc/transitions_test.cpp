// Transition candidates, thresholds and the fast distance against the per-pair reference.
#include <gtest/gtest.h>

#include "mgc/compile.hpp"
#include "tiny_set.hpp"

namespace kiosk::mgc {
namespace {

using testing::add_take;
using testing::arm_clip;
using testing::empty_set;
using testing::random_frames;

// Take A: 40 random poses. Take B: 40 other random poses, with A's frames 20..29 copied to B's
// frames 5..14. With a window of 10 the only zero-distance pair is (A20, B5), so the only
// transitions under a tight threshold are A19 -> B5 and B4 -> A20 (local frames 19 -> 45 and
// 44 -> 20).
MotionSet copied_window_set() {
  std::vector<testing::ArmFrame> a = random_frames(40, 1), b = random_frames(40, 2);
  for (int t = 0; t < 10; ++t) b[static_cast<std::size_t>(5 + t)] = a[static_cast<std::size_t>(20 + t)];
  static Clip ca, cb;
  ca = arm_clip(a), cb = arm_clip(b);
  MotionSet set = empty_set();
  add_take(set, "A", ca);
  add_take(set, "B", cb);
  return set;
}

StatePoses poses_of(const MotionSet& set) {
  std::vector<std::uint32_t> frames(set.frame_count());
  for (std::uint32_t f = 0; f < set.frame_count(); ++f) frames[f] = f;
  return state_poses(set, world_joint_positions(set), frames, std::vector<double>(4, 1.0));
}

TEST(Transitions, CopiedWindowGivesExactlyTheHandComputedJumps) {
  const MotionSet set = copied_window_set();
  const StatePoses poses = poses_of(set);
  DistanceOptions d;
  d.window_frames = 10;
  const auto candidates = find_local_minima(poses, d);
  ThresholdOptions t;
  t.threshold_m = 1e-4;
  const auto jumps = transitions_under(candidates, t.threshold_m, poses);
  ASSERT_EQ(jumps.size(), 2u);
  EXPECT_EQ(jumps[0].from, 19u);
  EXPECT_EQ(jumps[0].to, 45u);
  EXPECT_EQ(jumps[1].from, 44u);
  EXPECT_EQ(jumps[1].to, 20u);
  EXPECT_LT(jumps[0].rms_m, 1e-5f);
}

TEST(Transitions, FastDistanceMatchesPerPairReference) {
  const MotionSet set = copied_window_set();
  const StatePoses poses = poses_of(set);
  for (bool align : {false, true}) {
    DistanceOptions d;
    d.window_frames = 6;
    d.align_2d = align;
    d.tile = 17;  // many tiles, so tile borders are crossed
    d.threads = 2;
    const auto fast = find_local_minima(poses, d);
    const auto slow = reference_local_minima(poses, d, poses.rows());
    ASSERT_EQ(fast.size(), slow.size()) << "align " << align;
    for (std::size_t k = 0; k < fast.size(); ++k) {
      EXPECT_EQ(fast[k].i, slow[k].i);
      EXPECT_EQ(fast[k].j, slow[k].j);
      EXPECT_NEAR(fast[k].rms_m, slow[k].rms_m, 1e-5);
      EXPECT_NEAR(fast[k].yaw_rad, slow[k].yaw_rad, 1e-4);
    }
  }
}

TEST(Transitions, AlignmentRecoversRotationAndShiftWithAtan2) {
  // Take B is take A turned by 2.5 rad (beyond +-pi/2, where atan would pick the wrong
  // quadrant) about +y and moved; the aligned distance of matching windows is zero.
  Clip a = arm_clip(testing::smooth_frames(30, 0));
  const double yaw = 2.5;
  Clip b = transform_clip(a, Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY()).toRotationMatrix(), {0.4, 0, -0.2});
  MotionSet set = empty_set();
  add_take(set, "A", a);
  add_take(set, "B", b);
  const StatePoses poses = poses_of(set);
  double got_yaw = 0, ox = 0, oz = 0;
  const double aligned = reference_window_distance(poses, 5, 35, 10, true, &got_yaw, &ox, &oz);
  EXPECT_NEAR(aligned, 0.0, 1e-8);
  EXPECT_NEAR(std::remainder(got_yaw + yaw, 2 * M_PI), 0.0, 1e-5);  // B -> A undoes the turn
  EXPECT_GT(reference_window_distance(poses, 5, 35, 10, false), 0.1);
}

TEST(Transitions, TooLowThresholdSaysWhichThresholdWouldWork) {
  const MotionSet set = copied_window_set();
  const StatePoses poses = poses_of(set);
  DistanceOptions d;
  auto candidates = find_local_minima(poses, d);
  for (auto& c : candidates) c.rms_m += 0.05f;  // no exact match left
  ThresholdOptions t;
  t.threshold_m = 0.001;
  auto r = choose_threshold(candidates, t, "explain");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("state \"explain\""), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find("at least"), std::string::npos) << r.error().message;
}

TEST(Transitions, DefaultThresholdIsAQuantileOfTheCandidates) {
  std::vector<Candidate> c;
  for (int k = 0; k < 101; ++k) c.push_back({0, static_cast<std::uint32_t>(k + 20), 0.01f * k});
  auto r = choose_threshold(c, ThresholdOptions{}, "s");
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(*r, 0.25, 1e-6);
}

}  // namespace
}  // namespace kiosk::mgc
