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

TEST(BoardConfig, Kinect2DepthKeys) {
  auto c = parse_board_config("[board]\nname = \"box\"\n[depth]\nbackend = \"kinect2\"\nserial = \"057120633647\"\n"
                              "bilateral_filter = true\nedge_filter = true\n",
                              "board.toml");
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_EQ(c->depth_backend, "kinect2");
  EXPECT_EQ(c->depth_serial, "057120633647");
  EXPECT_TRUE(c->depth_bilateral_filter);
  EXPECT_TRUE(c->depth_edge_filter);
  EXPECT_EQ(error_of("[board]\nname = \"x\"\n[depth]\nbackend = \"kinect2\"\nedge_filter = \"yes\"\n"),
            "board.toml:5: depth.edge_filter: must be true or false");
  EXPECT_NE(error_of("[board]\nname = \"x\"\n[depth]\nbackend = \"kinect1\"\n").find("depth.backend"), std::string::npos);
}

// A misspelt or stale setting would otherwise keep its default without a word.
TEST(BoardConfig, UnknownKeysAreRefused) {
  EXPECT_EQ(error_of("[board]\nname = \"x\"\n[display]\nwidht_px = 640\n"),
            "board.toml:4: display.widht_px: unknown key (no such setting here: a typo?)");
  EXPECT_EQ(error_of("[board]\nname = \"x\"\n[[input.line]]\nname = \"up\"\ndebounce = 5\n"),
            "board.toml:5: input.line[0].debounce: unknown key (no such setting here: a typo?)");
  EXPECT_EQ(error_of("[board]\nname = \"x\"\n[dispaly]\nwidth_px = 640\n"),
            "board.toml:4: dispaly.width_px: unknown key (no such setting here: a typo?)");
  EXPECT_EQ(error_of("[board]\nname = \"x\"\n[display]\nwidth_px = 640\n[[input.line]]\nname = \"up\"\n"), "(no error)");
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
