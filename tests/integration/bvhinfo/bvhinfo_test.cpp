// bvhinfo as a content author runs it: JSON keys and values on CMU 01_01.bvh, the frame-0
// head height, and one error line with a non-zero exit for a malformed file.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

namespace {

const std::string kBvhinfo = std::string(KIOSK_BIN_DIR) + "/bvhinfo";
const std::string kCmu = "/usr/share/assimp/models/BVH/01_01.bvh";

struct Outcome {
  int exit_code = -1;
  std::string out;  // stdout and stderr together
};

Outcome run(const std::string& args) {
  Outcome r;
  FILE* pipe = popen((kBvhinfo + " " + args + " 2>&1").c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf{};
  for (std::size_t n; (n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0;) r.out.append(buf.data(), n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

int index_of(const nlohmann::json& list, const std::string& name) {
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (list[i] == name) return static_cast<int>(i);
  }
  return -1;
}

TEST(Bvhinfo, Cmu0101Json) {
  if (!std::filesystem::exists(kCmu)) GTEST_SKIP() << kCmu << " absent (Debian package assimp-testmodels)";
  const Outcome r = run(kCmu + " --scale 0.056444 --frame 0 --json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["joints"].size(), 31u);
  EXPECT_EQ(j["parents"].size(), 31u);
  EXPECT_EQ(j["parents"][0], -1);
  EXPECT_EQ(j["joints"][0], "Hips");
  EXPECT_EQ(j["end_sites"].size(), 7u);
  EXPECT_EQ(j["end_sites"][0], "LeftToeBase");
  EXPECT_EQ(j["frames"], 2752);
  EXPECT_DOUBLE_EQ(j["fps"].get<double>(), 120.0);
  EXPECT_NEAR(j["duration_s"].get<double>(), 2751.0 / 120.0, 1e-9);
  ASSERT_EQ(j["positions_m"].size(), 31u);
  ASSERT_EQ(j["end_site_positions_m"].size(), 7u);
  for (std::size_t i = 1; i < j["parents"].size(); ++i) {
    EXPECT_GE(j["parents"][i].get<int>(), 0);
    EXPECT_LT(j["parents"][i].get<int>(), static_cast<int>(i));
  }
  const int head = index_of(j["joints"], "Head");
  const int hips = index_of(j["joints"], "Hips");
  ASSERT_GE(head, 0);
  const double above = j["positions_m"][head][1].get<double>() - j["positions_m"][hips][1].get<double>();
  EXPECT_GT(above, 0.4);
  EXPECT_LT(above, 0.8);
  std::printf("01_01.bvh frame 0: head %.4f m above the hips\n", above);
}

TEST(Bvhinfo, WithoutFrameHasNoPositions) {
  if (!std::filesystem::exists(kCmu)) GTEST_SKIP() << kCmu << " absent";
  const Outcome r = run(kCmu + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_FALSE(j.contains("positions_m"));
  EXPECT_EQ(j["channels"][0], "Xposition Yposition Zposition Zrotation Yrotation Xrotation");
}

TEST(Bvhinfo, TextOutputNamesTheCounts) {
  if (!std::filesystem::exists(kCmu)) GTEST_SKIP() << kCmu << " absent";
  const Outcome r = run(kCmu);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("joints 31, end sites 7, channels 96, frames 2752, fps 120"), std::string::npos) << r.out;
}

TEST(Bvhinfo, MalformedFileGivesOneLineAndNonZeroExit) {
  const std::string path = (std::filesystem::temp_directory_path() / "kiosk_bvhinfo_bad.bvh").string();
  std::ofstream(path) << "HIERARCHY\nROOT a\n{\n  OFFSET 0 0 0\n  CHANNELS 3 Zrotation Qrotation Yrotation\n}\n";
  const Outcome r = run(path);
  std::filesystem::remove(path);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_EQ(r.out, "bvhinfo: " + path + ":5: unknown channel 'Qrotation'\n");
}

TEST(Bvhinfo, FrameOutOfRangeIsAnError) {
  if (!std::filesystem::exists(kCmu)) GTEST_SKIP() << kCmu << " absent";
  const Outcome r = run(kCmu + " --frame 2752");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.out.find("out of range"), std::string::npos) << r.out;
}

TEST(Bvhinfo, BadArgumentsAreNamed) {
  const Outcome r = run("--frobnicate");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("bvhinfo: unknown option '--frobnicate'"), std::string::npos) << r.out;
  EXPECT_EQ(run("--help").exit_code, 0);
  EXPECT_NE(run("--help").out.find("usage: bvhinfo"), std::string::npos);
}

}  // namespace
