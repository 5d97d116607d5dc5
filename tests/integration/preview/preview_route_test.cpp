// tools/preview end to end on the default content: a short route rendered small and sparse
// (320x180, every 10th tick) writes frames and a contact sheet; --variant all makes frames three
// panels wide; an unknown destination and a map made for another board are refused by name.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "render/image_io/png_image.hpp"

namespace {

const std::string kData = std::string(KIOSK_BUILD_DIR) + "/data";
const std::string kMotion = kData + "/motion.blob";
const std::string kMap = kData + "/map.blob";

struct Ran {
  int status = -1;
  std::string output;  // stdout and stderr
};

Ran run(const std::string& args) {
  const std::string cmd = std::string(KIOSK_BIN_DIR) + "/preview " + args + " 2>&1";
  Ran r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), pipe)) r.output += buf.data();
  r.status = pclose(pipe);
  return r;
}

std::string out_dir(const std::string& name) {
  const std::string dir = std::string(KIOSK_BUILD_DIR) + "/preview-out/" + name;
  std::filesystem::remove_all(dir);
  return dir;
}

std::string route_args(const std::string& map, const std::string& to) {
  return "--motion " + kMotion + " --map " + map + " --from here --to " + to;
}

TEST(PreviewRoute, RendersARouteToFramesAndAContactSheet) {
  const std::string out = out_dir("library");
  const Ran r = run(route_args(kMap, "library") + " --size 320x180 --every 10 --out " + out);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("legs"), std::string::npos) << r.output;
  auto first = kiosk::render::read_png(out + "/frame_00000.png");
  ASSERT_TRUE(first) << first.error().message;
  EXPECT_EQ(first->width, 320);
  EXPECT_EQ(first->height, 180);
  // ~1 s of idle either side plus the explanation, every 10th tick of 30 fps.
  EXPECT_TRUE(std::filesystem::exists(out + "/frame_00007.png")) << r.output;
  auto sheet = kiosk::render::read_png(out + "/contact.png");
  ASSERT_TRUE(sheet) << sheet.error().message;
  EXPECT_GT(sheet->width, 320);
  EXPECT_GT(sheet->height, 180);
}

TEST(PreviewRoute, AllVariantsSideBySideAreThreePanelsWide) {
  const std::string out = out_dir("all");
  const Ran r = run(route_args(kMap, "図書館") + " --variant all --size 320x180 --every 15 --out " + out);
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* v : {"ik-only", "no-correction", "full"}) EXPECT_NE(r.output.find(v), std::string::npos) << r.output;
  auto frame = kiosk::render::read_png(out + "/frame_00000.png");
  ASSERT_TRUE(frame) << frame.error().message;
  EXPECT_EQ(frame->width, 3 * 320);
  EXPECT_EQ(frame->height, 180);
  EXPECT_TRUE(std::filesystem::exists(out + "/contact.png"));
}

TEST(PreviewRoute, RefusesAnUnknownDestinationByName) {
  const Ran r = run(route_args(kMap, "atlantis") + " --size 320x180 --out " + out_dir("unknown"));
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("no destination 'atlantis'"), std::string::npos) << r.output;
}

TEST(PreviewRoute, RefusesAMapForAnotherBoard) {
  // The campus map compiled for a 1.5 m wide board: the guide was captured at a 1.2 m one.
  const std::string dir = out_dir("wide-board");
  std::filesystem::create_directories(dir);
  std::ifstream in(std::string(KIOSK_SOURCE_DIR) + "/data/maps/campus/map.toml");
  std::stringstream toml;
  toml << in.rdbuf();
  const std::string wide = std::regex_replace(toml.str(), std::regex("width_m = 1\\.2"), "width_m = 1.5");
  ASSERT_NE(wide, toml.str());
  std::ofstream(dir + "/map.toml") << wide;
  const std::string mapc = std::string(KIOSK_BIN_DIR) + "/mapc " + dir + "/map.toml -o " + dir + "/map.blob > /dev/null 2>&1";
  ASSERT_EQ(std::system(mapc.c_str()), 0) << mapc;
  const Ran r = run(route_args(dir + "/map.blob", "library") + " --size 320x180 --out " + dir + "/out");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("board"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(dir + "/map.blob"), std::string::npos) << r.output;
}

TEST(PreviewRoute, RefusesABvhWithRouteOptions) {
  const Ran r = run("--bvh x.bvh --to library --out " + out_dir("mixed"));
  EXPECT_EQ(WEXITSTATUS(r.status), 2) << r.output;
}

}  // namespace
