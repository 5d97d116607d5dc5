// dataset.toml: what the reader accepts, what it refuses (naming file and key), and that the
// writer's output reads back the same.
#include <gtest/gtest.h>

#include "dataset/dataset.hpp"

namespace kiosk::dataset {
namespace {

const char* kMinimal = R"(
[dataset]
format_version = 1
name = "tiny"
fps = 30
units = "cm"
up_axis = "y"

[board]
origin = [-200.0, 90.0, 150.0]
u_axis = [0, 0, -1]
v_axis = [0, 1, 0]
width_m = 1.2
height_m = 0.9

[skeleton]
fingertip = "RightIndex3_end"
[skeleton.joints]
right_shoulder = "RightShoulder"

[states]
names = ["idle", "explain"]
explain = "explain"

[[takes]]
name = "t1"
guide = "t1.bvh"
annotation = "t1.anvil"

[[takes]]
name = "t2"
guide = "/abs/t2.bvh"
state = "idle"
)";

LoadOptions no_files() {
  LoadOptions o;
  o.require_files = false;
  return o;
}

TEST(Dataset, ParsesEveryFieldOfAMinimalFile) {
  auto d = parse_dataset(kMinimal, "tiny.toml", "/data", no_files());
  ASSERT_TRUE(d) << d.error().message;
  EXPECT_EQ(d->name, "tiny");
  EXPECT_DOUBLE_EQ(d->metres_per_unit, 0.01);
  EXPECT_EQ(d->fingertip, "RightIndex3_end");
  EXPECT_EQ(d->joint_for("right_shoulder"), "RightShoulder");
  EXPECT_EQ(d->joint_for("left_knee"), "");
  ASSERT_EQ(d->takes.size(), 2u);
  EXPECT_EQ(d->takes[0].guide_path, "/data/t1.bvh");
  EXPECT_EQ(d->takes[1].guide_path, "/abs/t2.bvh");
  EXPECT_EQ(d->takes[1].state, "idle");
  EXPECT_NEAR(d->board.lower_edge_m, 0.9, 1e-12);  // from the origin's height
}

TEST(Dataset, BoardPoseMapsCaptureToWorldAndBack) {
  auto d = parse_dataset(kMinimal, "tiny.toml", "/data", no_files());
  ASSERT_TRUE(d);
  const BoardPose& b = d->board;
  // The lower-left corner lands on (0, 0.9, 0); one metre along u is x = 1; along the normal z.
  EXPECT_TRUE(b.capture_to_world(b.origin_m).isApprox(Eigen::Vector3d(0, 0.9, 0)));
  EXPECT_TRUE(b.capture_to_world(b.origin_m + b.u_axis).isApprox(Eigen::Vector3d(1, 0.9, 0)));
  EXPECT_TRUE(b.normal().isApprox(Eigen::Vector3d(1, 0, 0)));
  const Eigen::Vector3d p(0.3, 1.2, 0.7);
  EXPECT_TRUE(b.capture_to_world(b.world_to_capture(p)).isApprox(p));
}

TEST(Dataset, WriterOutputReadsBackTheSame) {
  auto d = parse_dataset(kMinimal, "tiny.toml", "/data", no_files());
  ASSERT_TRUE(d);
  auto again = parse_dataset(format_dataset(*d), "again.toml", "/data", no_files());
  ASSERT_TRUE(again) << again.error().message << "\n" << format_dataset(*d);
  EXPECT_EQ(again->takes.size(), d->takes.size());
  EXPECT_EQ(again->takes[0].annotation, "t1.anvil");
  EXPECT_TRUE(again->board.origin_m.isApprox(d->board.origin_m));
  EXPECT_EQ(again->joints, d->joints);
  EXPECT_EQ(again->states, d->states);
}

struct BadCase {
  std::string from, to, expect;
};

TEST(Dataset, ErrorsNameTheFileTheLineAndTheKey) {
  const BadCase cases[] = {
      {"units = \"cm\"", "units = \"furlong\"", ": dataset.units"},
      {"u_axis = [0, 0, -1]", "u_axis = [0, 1]", ": board.u_axis"},
      {"v_axis = [0, 1, 0]", "v_axis = [0, 0, -1]", ": board.v_axis"},
      {"explain = \"explain\"", "explain = \"walk\"", ": states.explain"},
      {"state = \"idle\"", "state = \"dance\"", ": takes[1].state"},
      {"fps = 30", "fps = -1", ": dataset.fps"},
      {"fingertip = \"RightIndex3_end\"", "fingertip = 3", ": skeleton.fingertip"},
      {"name = \"t2\"", "name = \"t1\"", ": takes[1].name"},
      {"format_version = 1", "format_version = 2", ": dataset.format_version"},
      {"[board]", "[board]\n[board]", "tiny.toml:"},
      {"fps = 30", "fps = 30\nfsp = 31", ": dataset.fsp: unknown key"},
      {"[board]", "[board]\nwidht_m = 1", ": board.widht_m: unknown key"},
      {"state = \"idle\"", "state = \"idle\"\nanotation = \"a\"", ": takes[1].anotation: unknown key"},
  };
  for (const auto& c : cases) {
    std::string text = kMinimal;
    const auto at = text.find(c.from);
    ASSERT_NE(at, std::string::npos) << c.from;
    text.replace(at, c.from.size(), c.to);
    auto d = parse_dataset(text, "tiny.toml", "/data", no_files());
    ASSERT_FALSE(d) << c.to;
    EXPECT_NE(d.error().message.find(c.expect), std::string::npos) << d.error().message;
    EXPECT_EQ(d.error().message.rfind("tiny.toml:", 0), 0u) << d.error().message;  // file:line: key: what
  }
}

TEST(Dataset, MissingFilesAreNamedWithTheirKey) {
  auto d = parse_dataset(kMinimal, "tiny.toml", "/nonexistent-dir");
  ASSERT_FALSE(d);
  EXPECT_NE(d.error().message.find("takes[0].guide: file not found"), std::string::npos) << d.error().message;
}

TEST(Dataset, MissingFileOnDiskIsAnError) {
  auto d = load_dataset("/nonexistent-dir/dataset.toml");
  ASSERT_FALSE(d);
  EXPECT_NE(d.error().message.find("/nonexistent-dir/dataset.toml"), std::string::npos);
}

}  // namespace
}  // namespace kiosk::dataset
