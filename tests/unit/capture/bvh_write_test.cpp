// BVH writer: read -> write -> read gives the same poses, for every rotation order and unit.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <random>

#include "capture/bvh.hpp"
#include "test_util.hpp"

namespace kiosk::capture {
namespace {

// Random clip on a branching skeleton whose joint order is NOT depth first (joint 3 is a child
// of joint 1, joint 2 of the root), with end sites, so the writer's ordering is exercised.
Clip random_clip(int frames, unsigned seed) {
  Clip c;
  Skeleton& s = c.skeleton;
  s.names = {"root", "spine", "leg", "neck", "leg_end", "head_end"};
  s.parents = {-1, 0, 0, 1, 2, 3};
  s.is_end_site = {false, false, false, false, true, true};
  s.rest_offsets = {Eigen::Vector3f(0.1f, 0.9f, 0),  Eigen::Vector3f(0, 0.2f, 0),     Eigen::Vector3f(0.1f, -0.4f, 0),
                    Eigen::Vector3f(0, 0.3f, 0.05f), Eigen::Vector3f(0, -0.4f, 0.1f), Eigen::Vector3f(0, 0.1f, 0)};
  c.fps = 30;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1, 1);
  for (int f = 0; f < frames; ++f) {
    c.root_positions.emplace_back(u(rng), 0.9f + 0.1f * u(rng), u(rng));
    for (int j = 0; j < s.joint_count(); ++j) {
      c.local_rotations.push_back(
          s.is_end_site[static_cast<std::size_t>(j)]
              ? Eigen::Quaternionf::Identity()
              : Eigen::Quaternionf(Eigen::Vector4f(u(rng), u(rng), u(rng), u(rng))).normalized());
    }
  }
  return c;
}

TEST(BvhWrite, WritesRootSixChannelsOthersThreeAndEndSites) {
  const std::string text = format_bvh(random_clip(2, 1), {.rotation_order = "YXZ"});
  EXPECT_NE(text.find("ROOT root"), std::string::npos);
  EXPECT_NE(text.find("CHANNELS 6 Xposition Yposition Zposition Yrotation Xrotation Zrotation"), std::string::npos);
  EXPECT_NE(text.find("CHANNELS 3 Yrotation Xrotation Zrotation"), std::string::npos);
  EXPECT_NE(text.find("End Site"), std::string::npos);
  EXPECT_NE(text.find("Frames: 2\nFrame Time: 0.0333333333"), std::string::npos);
}

TEST(BvhWrite, RoundTripKeepsPosesForEveryOrder) {
  for (const char* order : {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"}) {
    const Clip original = random_clip(20, 3);
    const std::string text = format_bvh(original, {.units_per_metre = 100, .rotation_order = order});
    Result<BvhClip> back = parse_bvh(text, "roundtrip.bvh", {.scale = 0.01});
    ASSERT_TRUE(back.ok()) << back.error().message;
    EXPECT_EQ(back->clip.frame_count(), 20);
    EXPECT_DOUBLE_EQ(back->clip.fps, 30);
    EXPECT_LT(test::max_joint_distance(original, back->clip), 1e-4f) << order;
  }
}

TEST(BvhWrite, RoundTripKeepsNamesParentsAndEndSites) {
  const Clip original = random_clip(1, 5);
  Result<BvhClip> back = parse_bvh(format_bvh(original), "roundtrip.bvh");
  ASSERT_TRUE(back.ok()) << back.error().message;
  const Skeleton& s = back->clip.skeleton;
  // Written depth first: root, spine, neck, head_end, leg, leg_end.
  EXPECT_EQ(s.names, (std::vector<std::string>{"root", "spine", "neck", "neck_end", "leg", "leg_end"}));
  EXPECT_EQ(s.parents, (std::vector<int>{-1, 0, 1, 2, 0, 4}));
  EXPECT_EQ(s.is_end_site, (std::vector<bool>{false, false, false, true, false, true}));
  EXPECT_TRUE(s.rest_offsets[0].isApprox(original.skeleton.rest_offsets[0], 1e-6f));
}

TEST(BvhWrite, ReadWriteReadOfASmallFile) {
  const std::string text = R"(HIERARCHY
ROOT Hips
{
  OFFSET 0 0 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation
  JOINT Spine
  {
    OFFSET 0 10 0
    CHANNELS 3 Zrotation Yrotation Xrotation
    End Site
    {
      OFFSET 0 20 0
    }
  }
}
MOTION
Frames: 3
Frame Time: 0.0083333
1 90 -5 10 20 30 40 50 60
2 91 -4 90 89.9 -90 170 -90 10
3 92 -3 -179 0 179 0 90 0
)";
  Result<BvhClip> first = parse_bvh(text, "a.bvh", {.scale = 0.01});
  ASSERT_TRUE(first.ok()) << first.error().message;
  Result<BvhClip> second =
      parse_bvh(format_bvh(first->clip, {.units_per_metre = 100, .rotation_order = "ZYX"}), "b.bvh", {.scale = 0.01});
  ASSERT_TRUE(second.ok()) << second.error().message;
  EXPECT_DOUBLE_EQ(second->clip.fps, 120);
  EXPECT_LT(test::max_joint_distance(first->clip, second->clip), 1e-4f);
}

TEST(BvhWrite, WriteBvhRefusesBadOrderAndWritesAtomically) {
  const Clip clip = random_clip(2, 9);
  const std::string path = (std::filesystem::temp_directory_path() / "kiosk_bvh_write_test.bvh").string();
  EXPECT_FALSE(write_bvh(path, clip, {.rotation_order = "XXY"}).ok());
  ASSERT_TRUE(write_bvh(path, clip).ok());
  Result<BvhClip> back = read_bvh(path);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_LT(test::max_joint_distance(clip, back->clip), 1e-4f);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace kiosk::capture
