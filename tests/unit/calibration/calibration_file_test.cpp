// calibration.toml: what is saved reads back the same, damaged files are refused naming the file
// and the key, and a save killed between its fsync and its rename leaves the old calibration.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>

#include "core/file_io.hpp"
#include "firmware/calibration/calibration_file.hpp"
#include "render/registration.hpp"

namespace kiosk::firmware {
namespace {

namespace fs = std::filesystem;

CalibrationRecord sample(double shift_px = 0) {
  CalibrationRecord r;
  r.board_width_m = 1.2, r.board_height_m = 0.9;
  r.image_width_px = 1920, r.image_height_px = 1080;
  r.marks = {{{"A lower-left", {0.02, 0.02}, {612.5 + shift_px, 731}},
              {"B lower-right", {1.18, 0.02}, {1310, 725.25}},
              {"C upper-right", {1.18, 0.88}, {1302, 208}},
              {"D upper-left", {0.02, 0.88}, {620, 214.75}}}};
  return r;
}

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("kiosk_calibration_" + name + "." + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void expect_same(const CalibrationRecord& a, const CalibrationRecord& b) {
  EXPECT_EQ(a.board_width_m, b.board_width_m);
  EXPECT_EQ(a.board_height_m, b.board_height_m);
  EXPECT_EQ(a.image_width_px, b.image_width_px);
  EXPECT_EQ(a.image_height_px, b.image_height_px);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(a.marks[i].name, b.marks[i].name);
    EXPECT_EQ(a.marks[i].board_m, b.marks[i].board_m);
    EXPECT_EQ(a.marks[i].px, b.marks[i].px);
  }
}

std::string error_of(const std::string& text) {
  auto r = parse_calibration(text, "cal.toml");
  return r ? std::string("(parsed)") : r.error().message;
}

TEST(CalibrationFile, SavedFileReadsBackTheSame) {
  const fs::path dir = scratch("roundtrip");
  const fs::path file = dir / "sub" / "calibration.toml";  // the folder is made
  ASSERT_TRUE(save_calibration(file, sample()));
  auto loaded = load_calibration(file);
  ASSERT_TRUE(loaded) << loaded.error().message;
  ASSERT_TRUE(loaded->has_value());
  expect_same(**loaded, sample());
  EXPECT_FALSE(fs::exists(file.string() + ".tmp"));
  fs::remove_all(dir);
}

TEST(CalibrationFile, NamesInQuotesSurviveTheText) {
  CalibrationRecord r = sample();
  r.marks[1].name = "B \"right\" \\ low\ttab \x7f";
  auto back = parse_calibration(calibration_text(r), "cal.toml");
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(back->marks[1].name, r.marks[1].name);
}

TEST(CalibrationFile, AbsentFileIsNoCalibration) {
  auto loaded = load_calibration("/nonexistent/kiosk/calibration.toml");
  ASSERT_TRUE(loaded);
  EXPECT_FALSE(loaded->has_value());
}

TEST(CalibrationFile, DamagedFilesAreRefusedNamingFileAndKey) {
  const std::string good = calibration_text(sample());
  EXPECT_EQ(error_of(good), "(parsed)");
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string t = good;
    t.replace(t.find(from), from.size(), to);
    return error_of(t);
  };
  EXPECT_NE(replaced("version = 1", "version = 2").find("cal.toml:3: calibration.version"), std::string::npos);
  EXPECT_NE(replaced("board_width_m = 1.2", "board_widht_m = 1.2").find("calibration.board_width_m"),
            std::string::npos);
  EXPECT_NE(replaced("image_height_px = 1080", "image_height_px = -5").find("calibration.image_height_px"),
            std::string::npos);
  EXPECT_NE(replaced("px = [620.0, 214.75]", "px = [620.0]").find("mark[3].px"), std::string::npos);
  EXPECT_NE(replaced("board_m = [1.18, 0.88]", "board_m = [1.5, 0.88]").find("mark[2].board_m: not on the board"),
            std::string::npos);
  std::string three = good.substr(0, good.rfind("[[mark]]"));
  EXPECT_NE(error_of(three).find("exactly 4 [[mark]]"), std::string::npos);
  EXPECT_NE(error_of(good + "extra = 1\n").find("unknown key"), std::string::npos);
  EXPECT_EQ(error_of("[calibration\n").rfind("cal.toml", 0), 0u);
  // A hand-edited file whose marks no longer solve: refused like a session.
  const std::string line = replaced("px = [1302.0, 208.0]", "px = [1310.0, 725.25]");
  EXPECT_NE(line.find("cal.toml: calibration: marks"), std::string::npos) << line;
}

TEST(CalibrationFile, ASaveKilledBeforeItsRenameLeavesTheOldCalibration) {
  const fs::path dir = scratch("killed");
  const fs::path file = dir / "calibration.toml";
  ASSERT_TRUE(save_calibration(file, sample()));
  const std::string before = *read_file_text(file.string());
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {  // the new file is written and fsynced, then the power goes
    (void)save_calibration(file, sample(40), [] { ::kill(::getpid(), SIGKILL); });
    ::_exit(0);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
  EXPECT_EQ(*read_file_text(file.string()), before);
  auto loaded = load_calibration(file);
  ASSERT_TRUE(loaded && loaded->has_value());
  expect_same(**loaded, sample());
  // The leftover temporary file does not stand in the way of the next save.
  EXPECT_TRUE(fs::exists(file.string() + ".tmp"));
  ASSERT_TRUE(save_calibration(file, sample(40)));
  EXPECT_EQ((*load_calibration(file))->marks[0].px.x(), 652.5);
  fs::remove_all(dir);
}

TEST(CalibrationFile, BoardMismatchSaysBothSizes) {
  EXPECT_EQ(board_mismatch(sample(), 1.2, 0.9), "");
  EXPECT_EQ(board_mismatch(sample(), 1.2005, 0.9), "");
  EXPECT_EQ(board_mismatch(sample(), 1.5, 1.0),
            "the calibration was made for a board of 1.2 x 0.9 m, the content's board is 1.5 x 1.0 m");
}

TEST(CalibrationFile, ProjectorCalibrationScalesToAnotherImageSize) {
  render::BoardGeometry board;  // lower-left at (0, 0.9)
  auto full = projector_calibration(sample(), board, 1920, 1080);
  auto half = projector_calibration(sample(), board, 960, 540);
  ASSERT_TRUE(full && half);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR((full->board_corners_px[i] / 2 - half->board_corners_px[i]).norm(), 0, 1e-6);
  // The marks land where they were measured.
  auto h = render::solve_board_homography(board, *full);
  ASSERT_TRUE(h);
  for (const auto& m : sample().marks)
    EXPECT_NEAR((h->to_px(board.lower_left_wall_m + m.board_m) - m.px).norm(), 0, 1e-6) << m.name;
}

}  // namespace
}  // namespace kiosk::firmware
