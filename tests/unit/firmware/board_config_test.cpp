#include "firmware/board/board_config.hpp"

#include <gtest/gtest.h>

namespace kiosk::firmware {
namespace {

std::string error_of(std::string_view toml) {
  auto c = parse_board_config(toml, "board.toml");
  return c ? std::string("(no error)") : c.error().message;
}

TEST(BoardConfig, TheSimBoardLoads) {
  auto c = load_board_config(KIOSK_SOURCE_DIR "/board/sim/board.toml");
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_EQ(c->name, "sim");
  EXPECT_GE(c->line_index("select"), 0);
  EXPECT_GE(c->line_index("presence"), 0);
  EXPECT_EQ(c->lines[static_cast<std::size_t>(c->line_index("presence"))].debounce_ms, 200);
  EXPECT_EQ(c->lines[static_cast<std::size_t>(c->line_index("select"))].debounce_ms, 20);
  // The depth camera hangs above the board and looks down into the room.
  const Eigen::Vector3f axis = c->depth_pose.camera_to_world.linear() * Eigen::Vector3f::UnitZ();
  EXPECT_GT(axis.z(), 0.5f);
  EXPECT_LT(axis.y(), -0.3f);
}

TEST(BoardConfig, ErrorsNameTheLineAndTheKey) {
  EXPECT_EQ(error_of("[board]\nname = \"x\"\n[display]\nwidth_px = -3\n"),
            "board.toml:4: display.width_px: must be between 16 and 7680 (is -3)");
  EXPECT_EQ(error_of("[board]\nname = \"x\"\n[guide]\nvariant = \"best\"\n"),
            "board.toml:4: guide.variant: is \"best\"; expected one of \"full\", \"no-correction\", \"ik-only\"");
  EXPECT_EQ(error_of("[board]\nname = \"x\"\n[depth]\nposition_m = [1, 2]\n"),
            "board.toml:4: depth.position_m: must be an array of 3 numbers");
  EXPECT_EQ(error_of("[board]\nname = \"x\"\n[[input.line]]\nname = \"up\"\n[[input.line]]\nname = \"up\"\n"),
            "board.toml:5: input.line[1].name: \"up\" is named twice");
  EXPECT_EQ(error_of("[board]\nname = \"x\"\n[loop]\nfps = \"thirty\"\n"), "board.toml:4: loop.fps: must be a number");
}

TEST(BoardConfig, TheBodyOverTheBoardKeys) {
  auto c = parse_board_config(
      "[board]\nname = \"x\"\n[display]\nbody_over_board = \"outline\"\nroute_over_body = true\n", "board.toml");
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_EQ(c->body_over_board, "outline");
  EXPECT_TRUE(c->route_over_body);
  auto defaults = parse_board_config("[board]\nname = \"x\"\n", "board.toml");
  ASSERT_TRUE(defaults) << defaults.error().message;
  EXPECT_EQ(defaults->body_over_board, "solid");
  EXPECT_FALSE(defaults->route_over_body);
  EXPECT_EQ(error_of("[board]\nname = \"x\"\n[display]\nbody_over_board = \"ghost\"\n"),
            "board.toml:4: display.body_over_board: is \"ghost\"; expected one of \"solid\", \"light\", \"outline\"");
  EXPECT_EQ(error_of("[board]\nname = \"x\"\n[display]\nbody_over_board = 1\n"),
            "board.toml:4: display.body_over_board: must be a string");
  EXPECT_EQ(error_of("[board]\nname = \"x\"\n[display]\nroute_over_body = \"yes\"\n"),
            "board.toml:4: display.route_over_body: must be true or false");
  EXPECT_NE(
      error_of("[board]\nname = \"x\"\n[display]\nbody_over = \"light\"\n").find("display.body_over: unknown key"),
      std::string::npos);
}

TEST(BoardConfig, Kinect2DepthKeys) {
  auto c = parse_board_config(
      "[board]\nname = \"box\"\n[depth]\nbackend = \"kinect2\"\nserial = \"057120633647\"\n"
      "bilateral_filter = true\nedge_filter = true\n",
      "board.toml");
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_EQ(c->depth_backend, "kinect2");
  EXPECT_EQ(c->depth_serial, "057120633647");
  EXPECT_TRUE(c->depth_bilateral_filter);
  EXPECT_TRUE(c->depth_edge_filter);
  EXPECT_EQ(error_of("[board]\nname = \"x\"\n[depth]\nbackend = \"kinect2\"\nedge_filter = \"yes\"\n"),
            "board.toml:5: depth.edge_filter: must be true or false");
  EXPECT_NE(error_of("[board]\nname = \"x\"\n[depth]\nbackend = \"kinect1\"\n").find("depth.backend"),
            std::string::npos);
}

// A misspelt or stale setting would otherwise keep its default without a word.
TEST(BoardConfig, UnknownKeysAreRefused) {
  EXPECT_EQ(error_of("[board]\nname = \"x\"\n[display]\nwidht_px = 640\n"),
            "board.toml:4: display.widht_px: unknown key (no such setting here: a typo?)");
  EXPECT_EQ(error_of("[board]\nname = \"x\"\n[[input.line]]\nname = \"up\"\ndebounce = 5\n"),
            "board.toml:5: input.line[0].debounce: unknown key (no such setting here: a typo?)");
  EXPECT_EQ(error_of("[board]\nname = \"x\"\n[dispaly]\nwidth_px = 640\n"),
            "board.toml:4: dispaly.width_px: unknown key (no such setting here: a typo?)");
  EXPECT_EQ(error_of("[board]\nname = \"x\"\n[display]\nwidth_px = 640\n[[input.line]]\nname = \"up\"\n"),
            "(no error)");
}

TEST(BoardConfig, SyntaxErrorsAndMissingNamesAreRefused) {
  EXPECT_EQ(error_of("[board\n").rfind("board.toml:1:", 0), 0u) << error_of("[board\n");
  EXPECT_NE(error_of("[display]\nwidth_px = 100\n").find("board.name: missing"), std::string::npos);
}

TEST(BoardConfig, AMissingFileIsNamed) {
  auto c = load_board_config("/nonexistent/board.toml");
  ASSERT_FALSE(c);
  EXPECT_NE(c.error().message.find("/nonexistent/board.toml"), std::string::npos);
}

}  // namespace
}  // namespace kiosk::firmware

namespace kiosk::firmware {
namespace {

constexpr const char* kKmsBoard = "[board]\nname = \"box\"\n[display]\nbackend = \"kms\"\n";

TEST(BoardConfig, TheVmBoardLoads) {
  auto c = load_board_config(KIOSK_SOURCE_DIR "/board/vm/board.toml");
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_EQ(c->display_backend, "kms");
  EXPECT_EQ(c->display_mode, "640x480");
}

TEST(BoardConfig, KmsDisplayKeys) {
  const std::string toml = std::string(kKmsBoard) +
                           "device = \"/dev/dri/card1\"\nconnector = \"HDMI-A-1\"\nmode = \"1920x1080@60\"\n"
                           "rotation = 180\nmirror = true\napi = \"legacy\"\n";
  auto c = parse_board_config(toml, "board.toml");
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_EQ(c->display_backend, "kms");
  EXPECT_EQ(c->display_device, "/dev/dri/card1");
  EXPECT_EQ(c->display_connector, "HDMI-A-1");
  EXPECT_EQ(c->display_mode, "1920x1080@60");
  EXPECT_EQ(c->display_rotation_deg, 180);
  EXPECT_TRUE(c->display_mirror);
  EXPECT_EQ(c->display_api, "legacy");
  auto defaults = parse_board_config(kKmsBoard, "board.toml");
  ASSERT_TRUE(defaults) << defaults.error().message;
  EXPECT_EQ(defaults->display_mode, "preferred");
  EXPECT_EQ(defaults->display_api, "auto");
}

TEST(BoardConfig, BadKmsValuesAreRefusedNamingTheKey) {
  EXPECT_EQ(error_of(std::string(kKmsBoard) + "rotation = 45\n"),
            "board.toml:5: display.rotation: 45 is not a rotation (0, 90, 180 or 270 degrees)");
  EXPECT_EQ(error_of(std::string(kKmsBoard) + "mode = \"1920x\"\n"),
            "board.toml:5: display.mode: \"1920x\" is not a mode (WIDTHxHEIGHT, WIDTHxHEIGHT@HZ or preferred)");
  EXPECT_EQ(error_of(std::string(kKmsBoard) + "api = \"fast\"\n"),
            "board.toml:5: display.api: is \"fast\"; expected one of \"auto\", \"atomic\", \"legacy\"");
  EXPECT_EQ(error_of(std::string(kKmsBoard) + "mirror = 1\n"), "board.toml:5: display.mirror: must be true or false");
  // The KMS mode gives the size; an offscreen board has no connector.
  EXPECT_NE(error_of(std::string(kKmsBoard) + "width_px = 1920\n").find("display.width_px: unknown key"),
            std::string::npos);
  EXPECT_NE(
      error_of("[board]\nname = \"x\"\n[display]\nconnector = \"HDMI-A-1\"\n").find("display.connector: unknown key"),
      std::string::npos);
}

}  // namespace
}  // namespace kiosk::firmware
