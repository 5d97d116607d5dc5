// Real captures: CMU files from Debian's assimp-testmodels and the Bandai-Namco clips in
// ../shared/realdata (MotionBuilder style: 6 channels on every joint, centimetres). Each test
// skips when its files are absent.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "capture/bvh.hpp"
#include "test_util.hpp"

namespace kiosk::capture {
namespace {

const std::string kAssimpBvh = "/usr/share/assimp/models/BVH/";
const std::string kBandai = std::string(KIOSK_REALDATA_DIR) + "/bandai-namco-motiondataset-1/";

int joint(const Clip& c, const std::string& name) {
  const std::optional<int> j = c.skeleton.find(name);
  EXPECT_TRUE(j.has_value()) << name;
  return j.value_or(0);
}

int real_joint_count(const Skeleton& s) {
  return static_cast<int>(std::count(s.is_end_site.begin(), s.is_end_site.end(), false));
}

TEST(RealBvh, Cmu0101) {
  const std::string path = kAssimpBvh + "01_01.bvh";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " absent (Debian package assimp-testmodels)";
  Result<BvhClip> r = read_bvh(path, {.scale = 0.056444});
  ASSERT_TRUE(r.ok()) << r.error().message;
  const Clip& c = r->clip;
  EXPECT_EQ(real_joint_count(c.skeleton), 31);
  EXPECT_EQ(c.frame_count(), 2752);
  EXPECT_DOUBLE_EQ(c.fps, 120);
  EXPECT_EQ(r->info.channels[0], "Xposition Yposition Zposition Zrotation Yrotation Xrotation");
  const auto p = test::model_positions(c, 0);
  const float head_above_hips = p[static_cast<std::size_t>(joint(c, "Head"))].y() - p[0].y();
  EXPECT_GT(head_above_hips, 0.4f);
  EXPECT_LT(head_above_hips, 0.8f);
}

TEST(RealBvh, CmuBoxingToes) {
  const std::string path = kAssimpBvh + "Boxing_Toes.bvh";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " absent (Debian package assimp-testmodels)";
  Result<BvhClip> r = read_bvh(path, {.scale = 0.01});
  ASSERT_TRUE(r.ok()) << r.error().message;
  const Clip& c = r->clip;
  EXPECT_EQ(real_joint_count(c.skeleton), 21);
  EXPECT_DOUBLE_EQ(c.fps, 100);
  EXPECT_EQ(r->info.channels[0], "Xposition Yposition Zposition Zrotation Xrotation Yrotation");
  EXPECT_EQ(r->info.ignored_frame_lines, 1);  // the file has one line more than "Frames: 3069"
  const auto p = test::model_positions(c, 0);
  const float head = p[static_cast<std::size_t>(joint(c, "Head"))].y();
  EXPECT_GT(head, 1.3f);
  EXPECT_LT(head, 1.9f);
}

TEST(RealBvh, CmuRoundTripThroughTheWriter) {
  const std::string path = kAssimpBvh + "01_01.bvh";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " absent";
  Result<BvhClip> first = read_bvh(path, {.scale = 0.056444});
  ASSERT_TRUE(first.ok()) << first.error().message;
  Clip clip = first->clip;
  clip.root_positions.resize(300);  // enough frames to cover varied poses, fast to compare
  clip.local_rotations.resize(300 * static_cast<std::size_t>(clip.skeleton.joint_count()));
  Result<BvhClip> second = parse_bvh(format_bvh(clip, {.units_per_metre = 100, .rotation_order = "ZYX"}),
                                     "01_01-rewritten.bvh", {.scale = 0.01});
  ASSERT_TRUE(second.ok()) << second.error().message;
  EXPECT_LT(test::max_joint_distance(clip, second->clip), 1e-4f);
}

// A person of human size. At frame 0 (standing upright in the "normal" style) the head's end
// site is 1.4-1.9 m above the floor (the lowest toe) and the hips 0.8-1.1 m; on every frame the
// feet stay near the floor and the head stays above 1 m (a bow lowers it). Measured: head end
// site 1.50-1.51 m, hips 0.93 m, toes 0.02-0.03 m at frame 0.
void expect_human_size(const Clip& c, const std::string& file) {
  const auto at = [&](const std::vector<Eigen::Vector3f>& p, int j) { return p[static_cast<std::size_t>(j)].y(); };
  const int head_end = joint(c, "Head_end");
  const int hips = joint(c, "Hips");
  const int toes_l = joint(c, "Toes_L_end");
  const int toes_r = joint(c, "Toes_R_end");
  const auto p0 = test::model_positions(c, 0);
  const float floor0 = std::min(at(p0, toes_l), at(p0, toes_r));
  EXPECT_GT(at(p0, head_end) - floor0, 1.4f) << file;
  EXPECT_LT(at(p0, head_end) - floor0, 1.9f) << file;
  EXPECT_GT(at(p0, hips) - floor0, 0.8f) << file;
  EXPECT_LT(at(p0, hips) - floor0, 1.1f) << file;
  for (int f = 0; f < c.frame_count(); f += 5) {
    const auto p = test::model_positions(c, f);
    const float floor = std::min(at(p, toes_l), at(p, toes_r));
    EXPECT_GT(floor, -0.05f) << file << " frame " << f;
    EXPECT_LT(floor, 0.15f) << file << " frame " << f;
    EXPECT_GT(at(p, head_end), 1.0f) << file << " frame " << f;
    EXPECT_LT(at(p, head_end), 1.9f) << file << " frame " << f;
  }
}

TEST(RealBvh, BandaiNamcoClipsGiveAPersonOfHumanSize) {
  if (!std::filesystem::exists(kBandai)) GTEST_SKIP() << kBandai << " absent";
  int files = 0;
  for (const char* name : {"dataset-1_guide_normal_001.bvh", "dataset-1_bow_normal_001.bvh",
                           "dataset-1_respond_normal_001.bvh", "dataset-1_call_normal_001.bvh"}) {
    const std::string path = kBandai + name;
    if (!std::filesystem::exists(path)) continue;
    Result<BvhClip> r = read_bvh(path, {.scale = 0.01});  // centimetres
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_EQ(r->info.joint_positions_used, JointPositionMode::kAbsolute) << name;
    EXPECT_EQ(r->info.folded_joint, "Hips") << name;
    EXPECT_LT(r->info.max_dropped_translation_m, 0.01) << name;
    EXPECT_EQ(real_joint_count(r->clip.skeleton), 22) << name;
    EXPECT_DOUBLE_EQ(r->clip.fps, 30) << name;
    expect_human_size(r->clip, name);
    ++files;
  }
  if (files == 0) GTEST_SKIP() << "no Bandai-Namco clip found in " << kBandai;
}

// Treating MotionBuilder-style values as added to the OFFSET doubles every bone: detection
// matters.
TEST(RealBvh, BandaiNamcoForcedAdditiveIsTwiceTheSize) {
  const std::string path = kBandai + "dataset-1_guide_normal_001.bvh";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " absent";
  Result<BvhClip> r = read_bvh(path, {.scale = 0.01, .joint_positions = JointPositionMode::kAddToOffset});
  ASSERT_TRUE(r.ok()) << r.error().message;
  const auto p = test::model_positions(r->clip, 0);
  EXPECT_GT(p[static_cast<std::size_t>(joint(r->clip, "Head_end"))].y(), 2.5f);
}

TEST(RealBvh, BandaiNamcoWalkKeepsItsTravel) {
  const std::string path = kBandai + "dataset-1_walk-left_normal_001.bvh";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " absent";
  Result<BvhClip> r = read_bvh(path, {.scale = 0.01});
  ASSERT_TRUE(r.ok()) << r.error().message;
  const int hips = joint(r->clip, "Hips");
  const auto first = test::model_positions(r->clip, 0)[static_cast<std::size_t>(hips)];
  const auto last = test::model_positions(r->clip, r->clip.frame_count() - 1)[static_cast<std::size_t>(hips)];
  EXPECT_GT((last - first).norm(), 1.0f);  // the walk covers metres, not zero
  for (int f = 0; f < r->clip.frame_count(); f += 5) {
    const auto p = test::model_positions(r->clip, f);
    const float floor = std::min(p[static_cast<std::size_t>(joint(r->clip, "Toes_L_end"))].y(),
                                 p[static_cast<std::size_t>(joint(r->clip, "Toes_R_end"))].y());
    EXPECT_LT(std::abs(floor - 0.03f), 0.1f) << "frame " << f;  // one foot stays down
  }
}

}  // namespace
}  // namespace kiosk::capture
