// board.toml's [calibration]: the enter buttons must be two to four of the board's lines and the
// calibration needs up, down, select and back; the file defaults beside the content slots.
#include <gtest/gtest.h>

#include "firmware/board/board_config.hpp"

namespace kiosk::firmware {
namespace {

const char* kLines = R"([board]
name = "t"
[[input.line]]
name = "up"
[[input.line]]
name = "down"
[[input.line]]
name = "select"
[[input.line]]
name = "back"
)";

std::string error_of(const std::string& extra) {
  auto b = parse_board_config(std::string(kLines) + extra, "/etc/kiosk/board.toml");
  return b ? std::string("(read)") : b.error().message;
}

TEST(CalibrationBoardConfig, EnterButtonsAndFile) {
  auto b = parse_board_config(std::string(kLines) +
                                  "[calibration]\nenter_buttons = [\"up\", \"down\"]\n"
                                  "file = \"cal/calibration.toml\"\n",
                              "/etc/kiosk/board.toml");
  ASSERT_TRUE(b) << b.error().message;
  EXPECT_EQ(b->calibration.enter_buttons, (std::vector<std::string>{"up", "down"}));
  EXPECT_EQ(b->calibration.file, "/etc/kiosk/cal/calibration.toml");
}

TEST(CalibrationBoardConfig, FileDefaultsToTheDataPartition) {
  auto none = parse_board_config(kLines, "b.toml");
  ASSERT_TRUE(none);
  EXPECT_TRUE(none->calibration.enter_buttons.empty());
  EXPECT_EQ(none->calibration.file, "/var/lib/guide-kiosk/calibration.toml");
  auto data = parse_board_config(std::string(kLines) + "[update]\ndata_dir = \"/data\"\n", "b.toml");
  ASSERT_TRUE(data);
  EXPECT_EQ(data->calibration.file, "/data/calibration.toml");  // beside /data/content/{a,b}
}

TEST(CalibrationBoardConfig, BadEnterButtonsAreRefusedNamingTheKey) {
  EXPECT_NE(error_of("[calibration]\nenter_buttons = [\"up\"]\n")
                .find("board.toml:12: calibration.enter_buttons: "
                      "must name two to four"),
            std::string::npos)
      << error_of("[calibration]\nenter_buttons = [\"up\"]\n");
  EXPECT_NE(error_of("[calibration]\nenter_buttons = [\"up\", \"talk\"]\n").find("\"talk\": the board has no such"),
            std::string::npos);
  EXPECT_NE(error_of("[calibration]\nenter_buttons = [\"up\", \"up\"]\n").find("named twice"), std::string::npos);
  EXPECT_NE(error_of("[calibration]\nenter = 1\n").find("calibration.enter: unknown key"), std::string::npos);
  auto no_back = parse_board_config(
      "[board]\nname = \"t\"\n[[input.line]]\nname = \"up\"\n[[input.line]]\nname = \"down\"\n"
      "[[input.line]]\nname = \"select\"\n[calibration]\nenter_buttons = [\"up\", \"down\"]\n",
      "b.toml");
  ASSERT_FALSE(no_back);
  EXPECT_NE(no_back.error().message.find("\"back\" is missing"), std::string::npos) << no_back.error().message;
}

}  // namespace
}  // namespace kiosk::firmware
