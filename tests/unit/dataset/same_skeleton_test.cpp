// Takes share one skeleton when their joints and bones agree; a joint with position channels
// (its OFFSET is where the take starts) and a zero-length end site are not bones.
#include <gtest/gtest.h>

#include <string>

#include "dataset/same_skeleton.hpp"

namespace kiosk::dataset {
namespace {

// Root with a moving Hips (position channels) and an arm of two bones ending in a hand site.
std::string bvh(double hips_x, double upper_arm, double hand_site) {
  return "HIERARCHY\nROOT Root\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation "
         "Yrotation\n JOINT Hips\n {\n  OFFSET " +
         std::to_string(hips_x) +
         " 90 0\n  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n  JOINT Arm\n  {\n   "
         "OFFSET 0 " +
         std::to_string(upper_arm) + " 0\n   CHANNELS 3 Zrotation Xrotation Yrotation\n   End Site\n   {\n    OFFSET " +
         std::to_string(hand_site) + " 0 0\n   }\n  }\n }\n}\nMOTION\nFrames: 1\nFrame Time: 0.0333333\n0 0 0 0 0 0 " +
         std::to_string(hips_x) + " 90 0 0 0 0 0 0 0\n";
}

capture::BvhClip clip(double hips_x, double upper_arm, double hand_site) {
  capture::BvhReadOptions o;
  o.scale = 0.01;  // centimetres
  auto c = capture::parse_bvh(bvh(hips_x, upper_arm, hand_site), "take.bvh", o);
  EXPECT_TRUE(c.ok()) << c.error().message;
  return c.ok() ? *c : capture::BvhClip{};
}

TEST(SameSkeleton, AMovingJointsStartingPlaceIsNoBone) {
  EXPECT_TRUE(same_skeleton(clip(0, 30, 8), clip(250, 30, 8), "b.bvh").ok());
}

TEST(SameSkeleton, BonesWithinTheToleranceAgree) {
  EXPECT_TRUE(same_skeleton(clip(0, 30, 8), clip(0, 30.3, 8), "b.bvh").ok());  // 3 mm
}

TEST(SameSkeleton, ALongerBoneIsNamed) {
  const auto s = same_skeleton(clip(0, 30, 8), clip(0, 34, 8), "b.bvh");
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("b.bvh: the bone to joint Arm is 340.0 mm long, 300.0 mm"), std::string::npos)
      << s.error().message;
}

TEST(SameSkeleton, AZeroLengthEndSiteSaysNothing) {
  EXPECT_TRUE(same_skeleton(clip(0, 30, 0), clip(0, 30, 8), "b.bvh").ok());
  EXPECT_FALSE(same_skeleton(clip(0, 30, 4), clip(0, 30, 8), "b.bvh").ok());
}

TEST(SameSkeleton, OtherJointsAreRefused) {
  auto other = clip(0, 30, 8);
  other.clip.skeleton.names[2] = "Elbow";
  const auto s = same_skeleton(clip(0, 30, 8), other, "b.bvh");
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("joint names or parents"), std::string::npos) << s.error().message;
}

}  // namespace
}  // namespace kiosk::dataset
