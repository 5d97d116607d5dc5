// mgc end to end: the real CMU BVH files of assimp-testmodels (one state), the Bandai-Namco
// clips (skipped when ../shared/realdata is absent), the error messages, and corrupted blobs
// refused by blobtool verify.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "core/file_io.hpp"
#include "motion/motion_database.hpp"

namespace {

namespace fs = std::filesystem;

struct Shell {
  int rc;
  std::string output;
};

Shell run(const std::string& command) {
  Shell r{0, ""};
  FILE* p = popen((command + " 2>&1").c_str(), "r");
  char buf[4096];
  while (p && fgets(buf, sizeof buf, p)) r.output += buf;
  r.rc = p ? pclose(p) : -1;
  return r;
}

fs::path scratch(const std::string& name) {
  fs::path d = fs::path(KIOSK_BUILD_DIR) / "test-scratch" / "mgc" / name;
  fs::create_directories(d);
  return d;
}

std::string cmu_dataset(const std::string& fingertip, const std::string& second = "01_03.bvh",
                        const std::string& threshold = "") {
  return std::string(R"([dataset]
format_version = 1
name = "cmu"
fps = 120
units = "custom"
metres_per_unit = 0.056444
up_axis = "y"
[paths]
captures = "/usr/share/assimp/models/BVH"
[board]
origin = [0.0, 0.9, -1.0]
u_axis = [1, 0, 0]
v_axis = [0, 1, 0]
width_m = 1.2
height_m = 0.9
[skeleton]
fingertip = ")") +
         fingertip + R"("
[states]
names = ["explain"]
explain = "explain"
[[takes]]
name = "01_01"
guide = "01_01.bvh"
state = "explain"
[[takes]]
name = "second"
guide = ")" +
         second + "\"\nstate = \"explain\"\n" + threshold;
}

std::string mgc() { return std::string(KIOSK_BIN_DIR) + "/mgc"; }

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

// Every in-graph frame reaches every other (forward and backward) inside its state.
void expect_strongly_connected(const kiosk::motion::MotionDatabase& db, std::uint32_t state) {
  const auto s = db.state(state);
  ASSERT_FALSE(s.graph_frames.empty());
  std::vector<std::vector<std::uint32_t>> reverse(db.frame_count());
  auto successors = [&](std::uint32_t f, auto&& visit) {
    if (auto n = db.next_frame(f)) visit(*n);
    for (const auto& t : db.transitions(f)) visit(t.to_frame);
  };
  for (std::uint32_t f : s.graph_frames) successors(f, [&](std::uint32_t g) { reverse[g].push_back(f); });
  for (int direction = 0; direction < 2; ++direction) {
    std::vector<char> seen(db.frame_count(), 0);
    std::vector<std::uint32_t> todo{s.graph_frames[0]};
    seen[todo[0]] = 1;
    std::size_t count = 1;
    while (!todo.empty()) {
      const std::uint32_t f = todo.back();
      todo.pop_back();
      auto visit = [&](std::uint32_t g) {
        if (!seen[g]) seen[g] = 1, ++count, todo.push_back(g);
      };
      if (direction == 0) successors(f, visit);
      else
        for (std::uint32_t g : reverse[f]) visit(g);
    }
    EXPECT_EQ(count, s.graph_frames.size()) << "direction " << direction;
  }
}

TEST(MgcIntegration, CmuFilesGiveAStronglyConnectedGraph) {
  const fs::path d = scratch("cmu");
  write(d / "dataset.toml", cmu_dataset("RThumb_end"));
  const Shell r = run(mgc() + " " + (d / "dataset.toml").string() + " -o " + (d / "motion.blob").string() + " --json " +
                      (d / "report.json").string() + " --threads 2");
  ASSERT_EQ(r.rc, 0) << r.output;
  const auto report = nlohmann::json::parse(*kiosk::read_file_text((d / "report.json").string()));
  const auto& explain = report["states"]["explain"];
  EXPECT_GT(explain["transitions"].get<int>(), 0);
  EXPECT_GT(explain["scc_frames"].get<int>(), 0);
  EXPECT_LE(report["max_fingertip_quantisation_error_mm"].get<double>(), 2.0);
  EXPECT_LE(report["blob_bytes"].get<double>(), 0.25 * report["raw_float_bytes"].get<double>());
  auto db = kiosk::motion::MotionDatabase::open_file((d / "motion.blob").string());
  ASSERT_TRUE(db.ok()) << db.error().message;
  expect_strongly_connected(*db, 0);
  EXPECT_EQ(run(std::string(KIOSK_BIN_DIR) + "/blobtool verify " + (d / "motion.blob").string()).rc, 0);
}

TEST(MgcIntegration, CorruptedBlobIsRefusedByBlobtoolVerify) {
  const fs::path d = scratch("corrupt");
  write(d / "dataset.toml", cmu_dataset("RThumb_end"));
  ASSERT_EQ(run(mgc() + " " + (d / "dataset.toml").string() + " -o " + (d / "motion.blob").string()).rc, 0);
  auto bytes = *kiosk::read_file_bytes((d / "motion.blob").string());
  bytes[bytes.size() / 2] ^= std::byte{0x10};
  std::ofstream(d / "bad.blob", std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  const Shell r = run(std::string(KIOSK_BIN_DIR) + "/blobtool verify " + (d / "bad.blob").string());
  EXPECT_NE(r.rc, 0);
  EXPECT_NE(r.output.find("bad.blob"), std::string::npos) << r.output;
  EXPECT_FALSE(kiosk::motion::MotionDatabase::open_file((d / "bad.blob").string()).ok());
}

TEST(MgcIntegration, ErrorsNameTheProblem) {
  const fs::path d = scratch("errors");
  auto expect_error = [&](const std::string& toml, const std::string& extra, const std::string& needle) {
    write(d / "dataset.toml", toml);
    const Shell r = run(mgc() + " " + (d / "dataset.toml").string() + " -o " + (d / "out.blob").string() + extra);
    EXPECT_NE(r.rc, 0) << needle;
    EXPECT_NE(r.output.find(needle), std::string::npos) << r.output;
  };
  expect_error(cmu_dataset("NoSuchTip"), "", "fingertip \"NoSuchTip\"");
  expect_error(cmu_dataset("RThumb_end", "missing.bvh"), "", "missing.bvh");
  expect_error(cmu_dataset("RThumb_end"), " --threshold-m 0.0001", "at least");
  // A second take with another skeleton (two joints) at the same rate.
  write(d / "other.bvh",
        "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation "
        "Yrotation\n"
        " JOINT RThumb\n {\n  OFFSET 0 10 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n  End Site\n  {\n   OFFSET 0 "
        "5 0\n  }\n }\n}\n"
        "MOTION\nFrames: 3\nFrame Time: 0.0083333\n0 0 0 0 0 0 0 0 0\n0 0 0 0 0 0 0 0 0\n0 0 0 0 0 0 0 0 0\n");
  expect_error(cmu_dataset("RThumb_end", (d / "other.bvh").string()), "", "skeleton");
  std::string no_frames = cmu_dataset("RThumb_end");
  no_frames.replace(no_frames.find("names = [\"explain\"]"), 19, "names = [\"explain\", \"idle\"]");
  expect_error(no_frames, "", "\"idle\" has no frames");
  EXPECT_FALSE(fs::exists(d / "out.blob"));  // no half blob after a failed build
}

TEST(MgcIntegration, BandaiNamcoGuideClipsGiveAGraph) {
  const fs::path real = fs::path(KIOSK_REALDATA_DIR) / "bandai-namco-motiondataset-1";
  if (!fs::exists(real)) GTEST_SKIP() << "no " << real << " (real data is optional)";
  std::string toml = R"([dataset]
format_version = 1
name = "bandai"
fps = 30
units = "cm"
up_axis = "y"
[paths]
captures = ")" + real.string() +
                     R"("
[board]
origin = [0.0, 90.0, -100.0]
u_axis = [1, 0, 0]
v_axis = [0, 1, 0]
width_m = 1.2
height_m = 0.9
[skeleton]
fingertip = "Hand_R_end"
[states]
names = ["explain"]
explain = "explain"
)";
  int takes = 0;
  for (const auto& e : fs::directory_iterator(real)) {
    const std::string name = e.path().filename().string();
    // Every guide clip together: their Hips has position channels (its OFFSET is where the
    // take starts), the bones agree, so they share one skeleton.
    if (name.find("_guide_") == std::string::npos || e.path().extension() != ".bvh") continue;
    toml += "[[takes]]\nname = \"" + e.path().stem().string() + "\"\nguide = \"" + name + "\"\nstate = \"explain\"\n";
    ++takes;
  }
  if (takes == 0) GTEST_SKIP() << "no guide clips in " << real;
  const fs::path d = scratch("bandai");
  write(d / "dataset.toml", toml);
  const Shell r = run(mgc() + " " + (d / "dataset.toml").string() + " -o " + (d / "motion.blob").string() + " --json " +
                      (d / "report.json").string());
  ASSERT_EQ(r.rc, 0) << r.output;
  auto db = kiosk::motion::MotionDatabase::open_file((d / "motion.blob").string());
  ASSERT_TRUE(db.ok()) << db.error().message;
  EXPECT_GT(db->state(0).transition_count, 0u);
  expect_strongly_connected(*db, 0);
  std::printf("%s", r.output.c_str());
}

}  // namespace
