// The default capture set: written by `performer --out`, re-read by `performer --check`
// through the project's importers, it meets the targets; it is deterministic for a
// seed; the dataset loads through kiosk_dataset as the motion-graph compiler will load it.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/file_io.hpp"
#include "dataset/take.hpp"
#include "run_tool.hpp"

namespace kiosk {
namespace {

namespace fs = std::filesystem;

class DefaultSet : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = (fs::temp_directory_path() / ("performer-default-" + std::to_string(::getpid()))).string();
    fs::remove_all(dir_);
    written_ = test::run_tool(test::performer() + " --out " + dir_ + " --seed 1 --takes 15");
    check_ = test::run_tool(test::performer() + " --check " + dir_ + " --json --sheet " + dir_ + "/sheet.png");
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static std::string dir_;
  static test::ToolRun written_, check_;
};
std::string DefaultSet::dir_;
test::ToolRun DefaultSet::written_, DefaultSet::check_;

TEST_F(DefaultSet, CheckMeetsTheTargets) {
  ASSERT_EQ(written_.status, 0) << written_.out;
  ASSERT_EQ(check_.status, 0) << check_.out;
  const auto j = nlohmann::json::parse(check_.out);
  EXPECT_EQ(j["takes"], 15);
  EXPECT_LE(j["foot_slide_max_cm"].get<double>(), 1.0);
  EXPECT_EQ(j["joint_limit_violations"], 0) << j["joint_limits"].dump(1);
  EXPECT_LE(j["fingertip_board_contact_max_cm"].get<double>(), 2.0);
  EXPECT_GT(j["contact_frames"].get<int>(), 0);
  EXPECT_GT(j["far_target_steps"].get<int>(), 0);
  EXPECT_EQ(j["far_targets_without_step"], 0);
  EXPECT_NEAR(j["explain_frames"].get<double>(), 12450, 0.05 * 12450);
  for (const char* s : {"idle", "greet", "listen", "explain", "point-space", "farewell"})
    EXPECT_GT(j["frames_by_state"][s].get<int>(), 0) << s;
  EXPECT_TRUE(fs::file_size(dir_ + "/sheet.png") > 10000);
}

// Issue 22's view measures for the capture itself (runtime/eval's GuideView, view_check.hpp):
// the guide stands beside what it points at, so its body hides little of the touched path and
// markers (before the stance moved beside the board: median 0.073, p95 0.135, max 0.265 over
// takes; now 0.044 / 0.098 / 0.105), and it greets the visitor facing them more often than not.
TEST_F(DefaultSet, GuideStandsBesideWhatItPointsAt) {
  ASSERT_EQ(check_.status, 0) << check_.out;
  const auto j = nlohmann::json::parse(check_.out);
  const auto& v = j["view"];
  ASSERT_FALSE(v.contains("error")) << v["error"];
  EXPECT_EQ(v["route_occluded_share"]["takes"], 15);
  EXPECT_LE(v["route_occluded_share"]["median"].get<double>(), 0.06);
  EXPECT_LE(v["route_occluded_share"]["p95"].get<double>(), 0.12);
  EXPECT_LE(v["route_occluded_share"]["max"].get<double>(), 0.15);
  EXPECT_GT(v["facing_visitor_share"]["frames"].get<int>(), 1000);
  EXPECT_GE(v["facing_visitor_share"]["greet"].get<double>(), 0.5);
  const double on_board = v["body_on_board_share"].get<double>();
  EXPECT_GE(on_board, 0.0);
  EXPECT_LE(on_board, 1.0);
}

// Human joint speeds (human-motion.md): no joint flips between frames (≤ 12 rad/s anywhere),
// head turns with human timing (p99 ≤ 5 rad/s for head and neck), the pointing arm moves at
// reaching speeds (p99 ≤ 6 rad/s for shoulder, elbow and wrist).
TEST_F(DefaultSet, JointSpeedsAreHuman) {
  ASSERT_EQ(check_.status, 0) << check_.out;
  const auto j = nlohmann::json::parse(check_.out);
  const auto& p99 = j["joint_speed_p99_rad_s"];
  const auto& max = j["joint_speed_max_rad_s"];
  ASSERT_TRUE(p99.contains("Head") && max.contains("RightWrist")) << p99.dump();
  EXPECT_FALSE(max.contains("RightIndex3_end"));  // end sites carry no rotation
  EXPECT_LE(j["joint_speed_max_overall_rad_s"].get<double>(), 12.0) << j["joint_speed_worst_at"];
  for (const auto& [joint, v] : max.items()) EXPECT_LE(v.get<double>(), 12.0) << joint;
  for (const char* joint : {"Head", "Neck"}) EXPECT_LE(p99[joint].get<double>(), 5.0) << joint;
  for (const char* side : {"Left", "Right"})
    for (const char* joint : {"Shoulder", "Elbow", "Wrist"}) {
      const std::string name = std::string(side) + joint;
      EXPECT_LE(p99[name].get<double>(), 6.0) << name;
    }
}

TEST_F(DefaultSet, LoadsThroughTheDatasetLibrary) {
  auto d = dataset::load_dataset(dir_ + "/dataset.toml");
  ASSERT_TRUE(d) << d.error().message;
  ASSERT_EQ(d->takes.size(), 15u);
  EXPECT_EQ(d->units, "cm");
  auto take = dataset::load_take(*d, 0);
  ASSERT_TRUE(take) << take.error().message;
  EXPECT_TRUE(take->guide.clip.skeleton.find(d->fingertip).has_value());
  EXPECT_FALSE(take->visitor.empty());
  EXPECT_NE(take->annotation.find_track("contact"), nullptr);
  // The board's lower-left corner maps to the world's (0, 0.9, 0).
  EXPECT_TRUE(d->board.capture_to_world(d->board.origin_m).isApprox(Eigen::Vector3d(0, 0.9, 0)));
}

TEST_F(DefaultSet, SameSeedWritesTheSameFiles) {
  const std::string again = dir_ + "-again";
  ASSERT_EQ(test::run_tool(test::performer() + " --out " + again + " --seed 1 --takes 15").status, 0);
  for (const char* f : {"take01_guide.bvh", "take02.anvil", "take02_visitor.csv"}) {
    auto a = read_file_text(dir_ + "/" + f), b = read_file_text(again + "/" + f);
    ASSERT_TRUE(a && b);
    EXPECT_EQ(*a, *b) << f;
  }
  fs::remove_all(again);
}

}  // namespace
}  // namespace kiosk
