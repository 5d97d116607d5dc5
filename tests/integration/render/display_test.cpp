// The offscreen display: opens on llvmpipe, reads frames back top-down, refuses bad input.
#include <GLES3/gl3.h>
#include <gtest/gtest.h>

#include <vector>

#include "hal/display_offscreen/offscreen_display.hpp"

namespace kiosk::hal {
namespace {

TEST(OffscreenDisplay, ReadsBackRowsTopToBottom) {
  auto d = open_offscreen_display({64, 32, EglPlatform::kSurfaceless});
  ASSERT_TRUE(d) << d.error().message;
  Display& display = **d;
  ASSERT_TRUE(display.begin_frame());
  glClearColor(1, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, 16, 64, 16);  // GL's y is up: this is the top half
  glClearColor(0, 1, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  ASSERT_TRUE(display.present());
  std::vector<std::uint8_t> px(64 * 32 * 4);
  ASSERT_TRUE(display.read_pixels(px));
  EXPECT_EQ(px[1], 255) << "row 0 is the top: green";
  EXPECT_EQ(px[(31 * 64) * 4 + 0], 255) << "last row is the bottom: red";
  EXPECT_NE(display.describe().find("OpenGL ES"), std::string::npos) << display.describe();
}

TEST(OffscreenDisplay, DevicePlatformAlsoWorks) {
  auto d = open_offscreen_display({32, 32, EglPlatform::kDevice});
  ASSERT_TRUE(d) << d.error().message;
  EXPECT_TRUE((*d)->begin_frame());
}

TEST(OffscreenDisplay, RefusesAnEmptySize) {
  auto d = open_offscreen_display({0, 1080, EglPlatform::kSurfaceless});
  ASSERT_FALSE(d);
  EXPECT_NE(d.error().message.find("outside 1..8192"), std::string::npos);
}

TEST(OffscreenDisplay, RefusesAReadBufferOfTheWrongSize) {
  auto d = open_offscreen_display({16, 16, EglPlatform::kSurfaceless});
  ASSERT_TRUE(d);
  std::vector<std::uint8_t> px(10);
  Status s = (*d)->read_pixels(px);
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("frame needs 1024"), std::string::npos);
}

}  // namespace
}  // namespace kiosk::hal
