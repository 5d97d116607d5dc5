// tools/preview end to end on the default content: a short route rendered small and sparse
// (320x180, every 10th tick) writes frames, a contact sheet and the guide's voice (voice.wav as
// long as the video, muxed into the MP4 as an audio stream); --variant all makes frames three
// panels wide; --voice none is silent; an unknown destination, a map made for another board and
// an unknown voice are refused by name; --sheet lays routes and visitors out on one sheet.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "core/wav.hpp"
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

bool have(const char* program) {
  return std::system(("command -v " + std::string(program) + " > /dev/null 2>&1").c_str()) == 0;
}

// The codec types of the streams in a media file, one per line ("video\naudio\n").
std::string stream_types(const std::string& file) {
  const std::string cmd = "ffprobe -v error -show_entries stream=codec_type -of csv=p=0 '" + file + "' 2>&1";
  std::string out;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return out;
  std::array<char, 256> buf{};
  while (std::fgets(buf.data(), buf.size(), pipe)) out += buf.data();
  pclose(pipe);
  return out;
}

std::string route_args(const std::string& map, const std::string& to) {
  return "--motion " + kMotion + " --map " + map + " --from here --to " + to;
}

std::string frame_file(const std::string& dir, int index) {
  char name[32];
  std::snprintf(name, sizeof name, "/frame_%05d.png", index);
  return dir + name;
}

// The voice of the run in `out`: as long as the video, audible, and in the MP4.
void expect_voice(const std::string& out, const std::string& output, int every) {
  EXPECT_NE(output.find("voice en-us"), std::string::npos) << output;
  int frames = 0;
  while (std::filesystem::exists(frame_file(out, frames))) ++frames;
  auto wav = kiosk::read_wav(out + "/voice.wav");
  ASSERT_TRUE(wav) << wav.error().message;
  EXPECT_EQ(wav->sample_rate, 22050);
  EXPECT_EQ(wav->channels, 1);
  EXPECT_NEAR(double(wav->frames()) / wav->sample_rate, frames * every / 30.0, 0.05);
  // Silent through the ~1 s of idle, speaking once the first leg is explained.
  auto loud_between = [&](double from_s, double to_s) {
    int loud = 0;
    for (std::size_t i = std::size_t(from_s * 22050); i < std::min(wav->samples.size(), std::size_t(to_s * 22050)); ++i)
      loud += std::abs(int(wav->samples[i])) > 2000;
    return loud;
  };
  EXPECT_EQ(loud_between(0.0, 0.95), 0) << "the voice starts before the first leg";
  EXPECT_GT(loud_between(0.95, 2.0), 1000) << "the voice is silent when the first leg starts";
  if (!have("ffmpeg") || !have("ffprobe")) return;  // no MP4 to check
  EXPECT_EQ(stream_types(out + "/preview.mp4"), "video\naudio\n") << output;
}

TEST(PreviewRoute, RendersARouteToFramesAContactSheetAndTheVoice) {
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
  expect_voice(out, r.output, 10);
}

TEST(PreviewRoute, VoiceNoneIsSilent) {
  const std::string out = out_dir("silent");
  const Ran r =
      run(route_args(kMap, "library") + " --voice none --size 320x180 --every 30 --max-frames 2 --out " + out);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out + "/voice.wav"));
  if (have("ffprobe") && std::filesystem::exists(out + "/preview.mp4")) {
    EXPECT_EQ(stream_types(out + "/preview.mp4"), "video\n");
  }
}

TEST(PreviewRoute, RefusesAnUnknownVoiceByName) {
  const Ran r = run(route_args(kMap, "library") + " --voice xx-nope --size 320x180 --out " + out_dir("bad-voice"));
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("xx-nope"), std::string::npos) << r.output;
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
  const std::string mapc =
      std::string(KIOSK_BIN_DIR) + "/mapc " + dir + "/map.toml -o " + dir + "/map.blob > /dev/null 2>&1";
  ASSERT_EQ(std::system(mapc.c_str()), 0) << mapc;
  const Ran r = run(route_args(dir + "/map.blob", "library") + " --size 320x180 --out " + dir + "/out");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("board"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(dir + "/map.blob"), std::string::npos) << r.output;
}

TEST(PreviewRoute, ASheetHasARowPerDestinationAndVisitor) {
  const std::string out = out_dir("sheet");
  const Ran r = run("--motion " + kMotion + " --map " + kMap +
                    " --sheet library,art_museum --sheet-frames 2 --body-over-board outline --route-over-body"
                    " --size 320x180 --out " +
                    out);
  ASSERT_EQ(r.status, 0) << r.output;
  auto sheet = kiosk::render::read_png(out + "/sheet.png");
  ASSERT_TRUE(sheet) << sheet.error().message;
  // Two thumbnails across, four rows (two destinations x the two default visitors), 4 px gaps;
  // each the panel cropped to the label, the board and the guide's place: narrower than 320.
  const int thumb_w = (sheet->width - 4) / 2 - 4, thumb_h = (sheet->height - 4) / 4 - 4;
  EXPECT_EQ(sheet->width, 2 * (thumb_w + 4) + 4);
  EXPECT_EQ(sheet->height, 4 * (thumb_h + 4) + 4);
  EXPECT_GT(thumb_w, 200);
  EXPECT_LT(thumb_w, 320);
  EXPECT_GT(thumb_h, 120);
  EXPECT_LE(thumb_h, 180);
  EXPECT_NE(r.output.find("Central Library"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("visitor at x 0.24"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("visitor at x 0.96"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("outline, route over body"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(frame_file(out, 0))) << "a sheet writes no frames";
}

TEST(PreviewRoute, RefusesBadSheetAndBodyOptions) {
  const std::string base = "--motion " + kMotion + " --map " + kMap + " --size 320x180 --out " + out_dir("bad-sheet");
  EXPECT_EQ(WEXITSTATUS(run(base + " --to library --body-over-board ghost").status), 2);
  EXPECT_EQ(WEXITSTATUS(run(base + " --sheet library,,gym").status), 2);
  EXPECT_EQ(WEXITSTATUS(run(base + " --to library --sheet-frames 2").status), 2);
  EXPECT_EQ(WEXITSTATUS(run(base + " --sheet library --to gym").status), 2);
  const Ran r = run(base + " --sheet library,atlantis");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("no destination 'atlantis'"), std::string::npos) << r.output;
}

TEST(PreviewRoute, RefusesABvhWithRouteOptions) {
  const Ran r = run("--bvh x.bvh --to library --out " + out_dir("mixed"));
  EXPECT_EQ(WEXITSTATUS(r.status), 2) << r.output;
}

}  // namespace
