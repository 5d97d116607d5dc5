// board.toml's keys for GPIO lines, lamps and the V4L2 depth camera: read, and refused with
// the file, line and key.
#include <gtest/gtest.h>

#include "firmware/board/board_config.hpp"

namespace kiosk::firmware {
namespace {

std::string error_of(std::string_view toml) {
  auto c = parse_board_config(toml, "board.toml");
  return c ? std::string("(no error)") : c.error().message;
}

TEST(BoardGpioConfig, TheGpioTestBoardLoads) {
  auto c = load_board_config(KIOSK_SOURCE_DIR "/tests/integration/gpio/gpio_board.toml");
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_EQ(c->input_backend, "gpio");
  EXPECT_EQ(c->input_chip, "kiosk-buttons");
  const InputLineConfig& down = c->lines[static_cast<std::size_t>(c->line_index("down"))];
  EXPECT_EQ(down.gpio.offset, 1);
  EXPECT_TRUE(down.gpio.active_low);
  EXPECT_EQ(down.gpio.bias, "pull-up");
  EXPECT_EQ(c->lines[static_cast<std::size_t>(c->line_index("presence"))].gpio.chip_line, "PIR");
  EXPECT_EQ(c->output_backend, "gpio");
  EXPECT_EQ(c->output_chip, "kiosk-buttons") << "the input's chip by default";
  ASSERT_EQ(c->outputs.size(), 6u);
  EXPECT_EQ(c->outputs[0].name, "listening");
  EXPECT_TRUE(c->outputs[3].gpio.active_low);
}

TEST(BoardGpioConfig, TheSimBoardHasRecordedLamps) {
  auto c = load_board_config(KIOSK_SOURCE_DIR "/board/sim/board.toml");
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_EQ(c->output_backend, "sim");
  EXPECT_EQ(c->outputs.size(), 6u);
}

TEST(BoardGpioConfig, GpioLinesNeedAChipAndOnePlaceEach) {
  EXPECT_EQ(error_of("[board]\nname = \"x\"\n[input]\nbackend = \"gpio\"\n"),
            "board.toml:?: input.chip: missing (backend \"gpio\" needs the chip: a path, a /dev name or its label)");
  EXPECT_EQ(
      error_of(
          "[board]\nname = \"x\"\n[input]\nbackend = \"gpio\"\nchip = \"gpiochip0\"\n[[input.line]]\nname = \"up\"\n"),
      "board.toml:6: input.line[0].offset: give exactly one of offset and chip_line (the line's name on the chip)");
  EXPECT_EQ(error_of("[board]\nname = \"x\"\n[input]\nbackend = \"gpio\"\nchip = \"c\"\n[[input.line]]\nname = \"up\"\n"
                     "offset = 3\nbias = \"pull-sideways\"\n"),
            "board.toml:9: input.line[0].bias: is \"pull-sideways\"; expected one of \"as-is\", \"disable\", "
            "\"pull-up\", \"pull-down\"");
}

TEST(BoardGpioConfig, LampsAreListeningOrABacklightOfAnInputLine) {
  EXPECT_EQ(error_of("[board]\nname = \"x\"\n[[input.line]]\nname = \"up\"\n[output]\nbackend = \"sim\"\n"
                     "[[output.line]]\nname = \"disco\"\n"),
            "board.toml:7: output.line[0].name: \"disco\" is neither \"listening\" nor \"backlight:<input line>\"");
  EXPECT_EQ(error_of("[board]\nname = \"x\"\n[[input.line]]\nname = \"up\"\n[output]\nbackend = \"sim\"\n"
                     "[[output.line]]\nname = \"backlight:down\"\n"),
            "board.toml:7: output.line[0].name: \"backlight:down\": the board has no input line \"down\"");
}

TEST(BoardV4l2Config, TheCameraKeysAreReadAndCheckedBeforeAnythingOpens) {
  auto c = parse_board_config(
      "[board]\nname = \"x\"\n[depth]\nbackend = \"v4l2\"\n"
      "device = \"usb-Intel_R__RealSense_TM__Depth_Camera_435-video-index0\"\n"
      "format = \"Z16\"\nfps = 30\nbuffers = 6\ndepth_units_mm = 0.1\n"
      "width_px = 640\nheight_px = 480\nfx_px = 385\nfy_px = 385\n",
      "board.toml");
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_EQ(c->depth_backend, "v4l2");
  EXPECT_EQ(c->depth_buffers, 6);
  EXPECT_DOUBLE_EQ(c->depth_units_mm, 0.1);
  EXPECT_EQ(c->depth_intrinsics.width_px, 640);
  EXPECT_EQ(error_of("[board]\nname = \"x\"\n[depth]\nbackend = \"v4l2\"\n"),
            "board.toml:?: depth.device: missing (backend \"v4l2\" needs the node: a path or a /dev/v4l/by-id name)");
  EXPECT_EQ(
      error_of("[board]\nname = \"x\"\n[depth]\nbackend = \"v4l2\"\ndevice = \"/dev/video0\"\nformat = \"YUYV\"\n"),
      "board.toml:6: depth.format: is \"YUYV\"; expected one of \"Z16\", \"Y16\"");
}

}  // namespace
}  // namespace kiosk::firmware
