// BVH reader: hierarchy, channel orders, units, end sites, and non-root translations.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "capture/bvh.hpp"
#include "test_util.hpp"

namespace kiosk::capture {
namespace {

using Eigen::Vector3f;

// Root with 6 channels (rotation order ZXY), one joint with Y X Z order, one End Site. Values
// in centimetres.
constexpr const char* kSmall = R"(HIERARCHY
ROOT Hips
{
  OFFSET 0 0 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  JOINT Spine
  {
    OFFSET 0 10 0
    CHANNELS 3 Yrotation Xrotation Zrotation
    End Site
    {
      OFFSET 0 20 0
    }
  }
}
MOTION
Frames: 2
Frame Time: 0.0333333
100 90 -50 0 0 0 0 0 0
100 90 -50 90 0 0 0 0 -90
)";

void expect_near(const Vector3f& actual, const Vector3f& expected, float tol = 1e-5f) {
  EXPECT_LT((actual - expected).norm(), tol) << actual.transpose() << " vs " << expected.transpose();
}

TEST(BvhRead, SmallFileGivesSkeletonAndFrames) {
  Result<BvhClip> r = parse_bvh(kSmall, "small.bvh", {.scale = 0.01});
  ASSERT_TRUE(r.ok()) << r.error().message;
  const Clip& c = r->clip;
  EXPECT_EQ(c.skeleton.names, (std::vector<std::string>{"Hips", "Spine", "Spine_end"}));
  EXPECT_EQ(c.skeleton.parents, (std::vector<int>{-1, 0, 1}));
  EXPECT_EQ(c.skeleton.is_end_site, (std::vector<bool>{false, false, true}));
  EXPECT_EQ(c.frame_count(), 2);
  EXPECT_DOUBLE_EQ(c.fps, 30);
  EXPECT_DOUBLE_EQ(r->info.frame_time_s, 0.0333333);
  EXPECT_EQ(r->info.channel_count, 9);
  EXPECT_EQ(r->info.channels[1], "Yrotation Xrotation Zrotation");
  EXPECT_EQ(r->info.channels[2], "");
  expect_near(c.skeleton.rest_offsets[2], Vector3f(0, 0.2f, 0));
  expect_near(c.root_positions[0], Vector3f(1, 0.9f, -0.5f));
}

TEST(BvhRead, FrameZeroIsTheRestPoseInMetres) {
  Result<BvhClip> r = parse_bvh(kSmall, "small.bvh", {.scale = 0.01});
  ASSERT_TRUE(r.ok()) << r.error().message;
  const auto p = test::model_positions(r->clip, 0);
  expect_near(p[1], Vector3f(1, 1.0f, -0.5f));
  expect_near(p[2], Vector3f(1, 1.2f, -0.5f));
}

// Frame 1: root Zrotation 90 turns +y into -x; Spine Zrotation -90 turns it back.
TEST(BvhRead, RotationsCompose) {
  Result<BvhClip> r = parse_bvh(kSmall, "small.bvh", {.scale = 0.01});
  ASSERT_TRUE(r.ok()) << r.error().message;
  const auto p = test::model_positions(r->clip, 1);
  expect_near(p[1], Vector3f(1 - 0.1f, 0.9f, -0.5f));
  expect_near(p[2], Vector3f(1 - 0.1f, 1.1f, -0.5f));
}

TEST(BvhRead, RotationIsTheProductInFileOrder) {
  const std::string text = R"(HIERARCHY
ROOT r
{
  OFFSET 0 0 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  End Site
  {
    OFFSET 1 0 0
  }
}
MOTION
Frames: 1
Frame Time: 0.01
0 0 0 30 40 50
)";
  Result<BvhClip> r = parse_bvh(text, "order.bvh");
  ASSERT_TRUE(r.ok()) << r.error().message;
  const float d = std::numbers::pi_v<float> / 180;
  const Eigen::Quaternionf expected = Eigen::AngleAxisf(30 * d, Vector3f::UnitZ()) *
                                      Eigen::AngleAxisf(40 * d, Vector3f::UnitX()) *
                                      Eigen::AngleAxisf(50 * d, Vector3f::UnitY());
  EXPECT_NEAR(std::abs(r->clip.local_rotations[0].dot(expected)), 1.0f, 1e-6f);
  EXPECT_DOUBLE_EQ(r->clip.fps, 100);
}

TEST(BvhRead, PositionChannelsInAnyOrderAndPlace) {
  const std::string text = R"(HIERARCHY
ROOT r
{
  OFFSET 1 2 3
  CHANNELS 6 Zrotation Zposition Xposition Yrotation Yposition Xrotation
  End Site
  {
    OFFSET 1 0 0
  }
}
MOTION
Frames: 1
Frame Time: 0.01
0 30 10 0 20 0
)";
  Result<BvhClip> r = parse_bvh(text, "any.bvh");
  ASSERT_TRUE(r.ok()) << r.error().message;
  // Additive (no non-root translations to say otherwise): OFFSET + values.
  expect_near(r->clip.root_positions[0], Vector3f(11, 22, 33));
}

TEST(BvhRead, EndSiteNamesAreMadeUnique) {
  const std::string text = R"(HIERARCHY
ROOT a
{
  OFFSET 0 0 0
  CHANNELS 3 Zrotation Xrotation Yrotation
  End Site { OFFSET 0 1 0 }
  JOINT a_end
  {
    OFFSET 1 0 0
    CHANNELS 3 Zrotation Xrotation Yrotation
  }
}
MOTION
Frames: 1
Frame Time: 0.01
0 0 0 0 0 0
)";
  Result<BvhClip> r = parse_bvh(text, "names.bvh");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->clip.skeleton.names, (std::vector<std::string>{"a", "a_end2", "a_end"}));
}

// Every joint with 6 channels, as in the Bandai-Namco clips. `values` are the child's position
// channel values; the OFFSET is (0, 50, 0).
std::string six_channel_file(const std::string& frame0, const std::string& frame1) {
  return "HIERARCHY\nROOT root\n{\n  OFFSET 0 0 0\n"
         "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
         "  JOINT hips\n  {\n    OFFSET 0 50 0\n"
         "    CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
         "    JOINT spine\n    {\n      OFFSET 0 10 0\n"
         "      CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
         "      End Site { OFFSET 0 5 0 }\n    }\n  }\n}\n"
         "MOTION\nFrames: 2\nFrame Time: 0.0333333\n" +
         frame0 + "\n" + frame1 + "\n";
}

TEST(BvhRead, DetectsValuesThatIncludeTheOffset) {
  const std::string text =
      six_channel_file("0 0 0 0 0 0 0 50 0 0 0 0 0 10 0 0 0 0", "0 0 0 0 0 0 30 52 0 0 0 0 0 10 0 0 0 0");
  Result<BvhClip> r = parse_bvh(text, "abs.bvh");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->info.joint_positions_used, JointPositionMode::kAbsolute);
  EXPECT_EQ(r->info.folded_joint, "hips");
  expect_near(r->clip.skeleton.rest_offsets[1], Vector3f(0, 50, 0));
  expect_near(r->clip.skeleton.rest_offsets[2], Vector3f(0, 10, 0));
  // The hips' walk (30 along x, 2 up) survives, folded into the root.
  const auto p = test::model_positions(r->clip, 1);
  expect_near(p[1], Vector3f(30, 52, 0));
  expect_near(p[3], Vector3f(30, 67, 0));
  EXPECT_DOUBLE_EQ(r->info.max_dropped_translation_m, 0);
}

TEST(BvhRead, DetectsValuesAddedToTheOffset) {
  const std::string text =
      six_channel_file("0 0 0 0 0 0 0 1 0 0 0 0 0 0 0 0 0 0", "0 0 0 0 0 0 0 1 0 0 0 0 0 2 0 0 0 0");
  Result<BvhClip> r = parse_bvh(text, "add.bvh");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->info.joint_positions_used, JointPositionMode::kAddToOffset);
  expect_near(r->clip.skeleton.rest_offsets[1], Vector3f(0, 51, 0));
  // The spine's change at frame 1 is dropped (documented), and reported.
  EXPECT_NEAR(r->info.max_dropped_translation_m, 2.0, 1e-12);
  const auto p = test::model_positions(r->clip, 1);
  expect_near(p[2], Vector3f(0, 61, 0));
}

TEST(BvhRead, ForcedModeOverridesDetection) {
  const std::string text =
      six_channel_file("0 0 0 0 0 0 0 50 0 0 0 0 0 10 0 0 0 0", "0 0 0 0 0 0 0 50 0 0 0 0 0 10 0 0 0 0");
  Result<BvhClip> r = parse_bvh(text, "forced.bvh", {.joint_positions = JointPositionMode::kAddToOffset});
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->info.joint_positions_used, JointPositionMode::kAddToOffset);
  expect_near(r->clip.skeleton.rest_offsets[1], Vector3f(0, 100, 0));
}

TEST(BvhRead, ExtraFrameLinesAreCountedNotRead) {
  std::string text = kSmall;
  text += "1 2 3 4 5 6 7 8 9\n\n";
  Result<BvhClip> r = parse_bvh(text, "extra.bvh");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->clip.frame_count(), 2);
  EXPECT_EQ(r->info.ignored_frame_lines, 1);
}

TEST(BvhRead, AcceptsCrLfAndTabs) {
  std::string text;
  for (char c : std::string(kSmall)) {
    if (c == '\n') text += "\r\n";
    else if (c == ' ') text += '\t';
    else text += c;
  }
  Result<BvhClip> r = parse_bvh(text, "crlf.bvh");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->clip.frame_count(), 2);
}

}  // namespace
}  // namespace kiosk::capture
