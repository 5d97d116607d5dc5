// Real captures through the same door: the CMU takes of assimp-testmodels and the
// Bandai-Namco guide clips, described by dataset.toml files in tests/data/datasets/, load
// through the importers and go through `performer --check`.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "dataset/take.hpp"
#include "run_tool.hpp"

namespace kiosk {
namespace {

namespace fs = std::filesystem;

const std::string kCmu = std::string(KIOSK_TEST_DATA_DIR) + "/datasets/cmu/dataset.toml";
const std::string kBandai = std::string(KIOSK_TEST_DATA_DIR) + "/datasets/bandai-namco/dataset.toml";
const std::string kBandaiRoot = std::string(KIOSK_REALDATA_DIR) + "/bandai-namco-motiondataset-1";

TEST(CmuDataset, LoadsBothTakesThroughTheImporters) {
  if (!fs::exists("/usr/share/assimp/models/BVH/01_01.bvh")) GTEST_SKIP() << "assimp-testmodels not installed";
  auto d = dataset::load_dataset(kCmu);
  ASSERT_TRUE(d) << d.error().message;
  ASSERT_EQ(d->takes.size(), 2u);
  const int frames[] = {2752, 4511};
  for (int i = 0; i < 2; ++i) {
    auto t = dataset::load_take(*d, i);
    ASSERT_TRUE(t) << t.error().message;
    EXPECT_EQ(t->guide.clip.frame_count(), frames[i]);
    EXPECT_NEAR(t->guide.clip.fps, 120, 0.1);
    EXPECT_TRUE(t->guide.clip.skeleton.find(d->fingertip).has_value());
    // Standing height in metres after the 0.056444 scale: hips about 1 m up.
    EXPECT_NEAR(t->guide.clip.root_positions[0].y(), 1.0, 0.1);
  }
}

TEST(CmuDataset, PerformerCheckReportsEveryState) {
  if (!fs::exists("/usr/share/assimp/models/BVH/01_01.bvh")) GTEST_SKIP() << "assimp-testmodels not installed";
  const auto r = test::run_tool(test::performer() + " --check " + kCmu + " --json");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["takes"], 2);
  long sum = 0;
  for (const char* s : {"stand", "locomotion", "turn", "climb"}) {
    EXPECT_GT(j["frames_by_state"][s].get<long>(), 0) << s;
    sum += j["frames_by_state"][s].get<long>();
  }
  EXPECT_NEAR(double(sum), 2752 + 4511, 4);
  EXPECT_EQ(j["explain_frames"], j["frames_by_state"]["locomotion"]);
  EXPECT_GT(j["stances"].get<int>(), 0);
  EXPECT_EQ(j["contact_frames"], 0);  // no wall map, no contact track
  // The view measures run on a real skeleton too: no touches to hide, no greeting to face.
  ASSERT_TRUE(j.contains("view"));
  EXPECT_FALSE(j["view"].contains("error")) << j["view"]["error"];
  EXPECT_EQ(j["view"]["route_occluded_share"]["takes"], 0);
  EXPECT_EQ(j["view"]["facing_visitor_share"]["frames"], 0);
}

TEST(BandaiNamcoDataset, GuideClipsGoThroughTheSameCheck) {
  if (!fs::exists(kBandaiRoot)) GTEST_SKIP() << kBandaiRoot << " absent";
  dataset::LoadOptions o;
  o.captures_root = kBandaiRoot;
  auto d = dataset::load_dataset(kBandai, o);
  ASSERT_TRUE(d) << d.error().message;
  ASSERT_EQ(d->takes.size(), 15u);
  auto t = dataset::load_take(*d, 0);
  ASSERT_TRUE(t) << t.error().message;
  EXPECT_TRUE(t->guide.clip.skeleton.find("Hand_R_end").has_value());
  const auto r =
      test::run_tool(test::performer() + " --check " + kBandai + " --captures-root " + kBandaiRoot + " --json");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["takes"], 15);
  EXPECT_EQ(j["explain_frames"], j["frames_total"]);  // every clip is one point-space take
  EXPECT_GT(j["explain_frames"].get<int>(), 2000);
}

TEST(BandaiNamcoDataset, WithoutTheRootTheMissingFileIsNamed) {
  auto d = dataset::load_dataset(kBandai);  // captures "." = the folder of the toml: no BVH there
  ASSERT_FALSE(d);
  EXPECT_NE(d.error().message.find("takes[0].guide: file not found"), std::string::npos) << d.error().message;
}

}  // namespace
}  // namespace kiosk
