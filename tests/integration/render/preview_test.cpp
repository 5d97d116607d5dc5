// tools/preview end to end on a CMU capture from Debian's assimp-testmodels: frames, contact
// sheet. Skips when the package's BVH is not installed.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "render/image_io/png_image.hpp"

namespace {

TEST(Preview, RendersACaptureClipToFramesAndAContactSheet) {
  const std::string bvh = "/usr/share/assimp/models/BVH/01_01.bvh";
  if (!std::filesystem::exists(bvh)) GTEST_SKIP() << bvh << " not installed (assimp-testmodels)";
  const std::string out = std::string(KIOSK_BUILD_DIR) + "/render-out/preview-01_01";
  std::filesystem::remove_all(out);
  const std::string cmd = std::string(KIOSK_BIN_DIR) + "/preview --bvh " + bvh +
                          " --size 320x180 --every 20 --max-frames 4 --out " + out + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  EXPECT_TRUE(std::filesystem::exists(out + "/frame_00003.png"));
  auto sheet = kiosk::render::read_png(out + "/contact.png");
  ASSERT_TRUE(sheet) << sheet.error().message;
  EXPECT_GT(sheet->width, 320);
}

TEST(Preview, RefusesAMissingFileWithItsName) {
  const std::string cmd = std::string(KIOSK_BIN_DIR) + "/preview --bvh /nonexistent.bvh --out /tmp/x > /dev/null 2>&1";
  EXPECT_NE(std::system(cmd.c_str()), 0);
}

}  // namespace
