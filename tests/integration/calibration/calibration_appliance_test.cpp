// guide-appliance's on-site calibration on the sim board. The "printed marks" are emulated: a
// keystoned, shifted projector (a known homography) shows the map's registration marks at known
// pixels; the scenario presses the buttons the documented way (a press is 1 px; held, 20 px/s
// after 0.4 s, 200 px/s after 1.4 s) to bring the crosshair from where the default framing
// starts it to the nearest pixel of each; the saved calibration must give the board's corners
// within 1 projector pixel of the truth.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "../appliance/run_appliance.hpp"
#include "../update/update_fixture.hpp"
#include "firmware/calibration/calibration_file.hpp"
#include "map/map_view.hpp"
#include "motion/motion_format.hpp"
#include "map/registration_names.hpp"
#include "render/projection.hpp"

namespace kiosk::firmware {
namespace {

namespace fs = std::filesystem;
using kiosk::testing::kAppliance;
using kiosk::testing::kContent;

constexpr int kWidth = 960, kHeight = 540;  // board/sim/board.toml's display

struct Marks {
  render::BoardGeometry board;
  std::array<Eigen::Vector2d, 4> board_m;  // the four nearest the corners, lower-left first
  std::array<std::string, 4> names;
};

Marks content_marks() {
  auto map = map::MapFile::open(kContent + "/map.blob");
  EXPECT_TRUE(map) << map.error().message;
  const map::BoardRecord& b = map->view().board();
  Marks m;
  m.board.lower_left_wall_m = {0, b.lower_edge_m};
  m.board.width_m = b.width_m, m.board.height_m = b.height_m;
  const auto marks = map->view().registration_marks();
  const auto corners = *map::corner_registration_marks(marks, b.width_m, b.height_m);
  for (int i = 0; i < 4; ++i) {
    const map::RegistrationMark& r = marks[corners[i]];
    m.board_m[i] = {r.u_m, r.v_m};
    m.names[i] = map::registration_mark_name(corners[i], r, b.width_m, b.height_m);
  }
  return m;
}

// The projector as mounted on site: the default framing's corners pushed about (a keystone),
// or the whole image turned 2.5 degrees about a point off its centre, 6 % smaller, and shifted.
render::Homography true_projector(const render::BoardGeometry& board, bool turned = false) {
  render::ProjectorCalibration c = render::default_stage_calibration(board, kWidth, kHeight);
  const Eigen::Vector2d push[4] = {{-23.4, 14.2}, {19.7, 6.1}, {8.3, -21.6}, {-12.9, -4.4}};
  const double a = 2.5 * 3.14159265358979 / 180;
  const Eigen::Matrix2d turn =
      0.94 * (Eigen::Matrix2d() << std::cos(a), -std::sin(a), std::sin(a), std::cos(a)).finished();
  const Eigen::Vector2d about(430, 250), shift(17.3, -11.8);
  for (int i = 0; i < 4; ++i)
    c.board_corners_px[i] = turned ? Eigen::Vector2d(about + turn * (c.board_corners_px[i] - about) + shift)
                                   : Eigen::Vector2d(c.board_corners_px[i] + push[i]);
  return *render::solve_board_homography(board, c);
}

// A scenario of button presses, in order.
class Script {
 public:
  explicit Script(double start_s) : t_(start_s) {}
  void press(const char* line, double hold_s) {
    char text[160];
    std::snprintf(text, sizeof text, "[[press]]\nat_s = %.4f\nline = \"%s\"\nhold_s = %.4f\n", t_, line, hold_s);
    presses_ += text;
    t_ += hold_s + 0.15;
  }
  // n px with one press: up moves +n (right, or up on the wall), down -n.
  void move(int n) {
    if (n == 0) return;
    const int k = std::abs(n);
    press(n > 0 ? "up" : "down", k == 1 ? 0.1 : (k <= 20 ? 0.4 + (k - 1 + 0.5) / 20 : 1.4 + (k - 21 + 0.5) / 200));
  }
  void select() { press("select", 0.1); }
  std::string text(double tail_s) const {
    return "[scenario]\nname = \"calibration\"\nduration_s = " + std::to_string(t_ + tail_s) + "\n" + presses_;
  }

 private:
  double t_;
  std::string presses_;
};

// The presses that put each mark's crosshair on the nearest pixel of where `truth` shows it.
void place_marks(Script& s, const Marks& m, const render::Homography& truth) {
  const auto framing =
      *render::solve_board_homography(m.board, render::default_stage_calibration(m.board, kWidth, kHeight));
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector2d wall = m.board.lower_left_wall_m + m.board_m[i];
    const Eigen::Vector2d start = framing.to_px(wall).array().round().matrix();
    const Eigen::Vector2d target = truth.to_px(wall).array().round().matrix();
    s.move(static_cast<int>(target.x() - start.x()));
    s.select();
    s.move(static_cast<int>(start.y() - target.y()));  // up is towards y = 0
    s.select();
  }
  s.select();  // the check pattern: save
}

std::string board_with_calibration(const fs::path& dir, const std::string& calibration_table) {
  std::ifstream in(kiosk::testing::kSimBoard);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::ofstream(dir / "board.toml") << text << "\n[calibration]\n" << calibration_table;
  return (dir / "board.toml").string();
}

void write(const fs::path& file, const std::string& text) { std::ofstream(file) << text; }

kiosk::testing::ApplianceRun appliance(const std::string& board, const fs::path& scenario, const std::string& more) {
  return kiosk::testing::run_command(kAppliance + " --fast --board " + board + " --content " + kContent +
                                     " --scenario " + scenario.string() + " --seconds 0.3 " + more);
}

// A record as a session on `truth` would have saved it (marks at their exact pixels).
CalibrationRecord record_through(const Marks& m, const render::Homography& truth) {
  CalibrationRecord r;
  r.board_width_m = m.board.width_m, r.board_height_m = m.board.height_m;
  r.image_width_px = kWidth, r.image_height_px = kHeight;
  for (int i = 0; i < 4; ++i)
    r.marks[i] = {m.names[i], m.board_m[i], truth.to_px(m.board.lower_left_wall_m + m.board_m[i])};
  return r;
}

double worst_corner_error_px(const CalibrationRecord& saved, const Marks& m, const render::Homography& truth) {
  auto c = projector_calibration(saved, m.board, kWidth, kHeight);
  EXPECT_TRUE(c) << c.error().message;
  double worst = 0;
  const auto corners = m.board.corners_wall_m();
  for (int i = 0; i < 4; ++i) worst = std::max(worst, (c->board_corners_px[i] - truth.to_px(corners[i])).norm());
  return worst;
}

std::size_t frames_in(const fs::path& dir) {
  std::error_code ec;
  std::size_t n = 0;
  for (auto it = fs::directory_iterator(dir, ec); !ec && it != fs::directory_iterator(); ++it) ++n;
  return n;
}

class ScriptedCalibration : public ::testing::TestWithParam<bool> {};

TEST_P(ScriptedCalibration, ButtonsRecoverAKnownProjectorWithinAPixelAtTheCorners) {
  const fs::path dir = kiosk::testing::scratch_dir(GetParam() ? "calibration-turned" : "calibration-scripted");
  const Marks m = content_marks();
  const render::Homography truth = true_projector(m.board, GetParam());
  Script s(0.3);
  place_marks(s, m, truth);
  write(dir / "scenario.toml", s.text(2.0));
  const std::string board = board_with_calibration(dir, "file = \"data/calibration.toml\"\n");
  const auto run = appliance(board, dir / "scenario.toml",
                             "--calibrate --frames-out " + (dir / "out").string() + " --frame-every 60");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("projector calibration from " + (dir / "data/calibration.toml").string()),
            std::string::npos)
      << run.output;
  auto saved = load_calibration(dir / "data/calibration.toml");
  ASSERT_TRUE(saved && saved->has_value()) << (saved ? "no file" : saved.error().message) << "\n" << run.output;
  for (int i = 0; i < 4; ++i) EXPECT_EQ((*saved)->marks[i].name, m.names[i]);
  const double worst = worst_corner_error_px(**saved, m, truth);
  std::printf("%s projector: corner error, worst of 4: %.3f px (marks on the nearest pixel)\n",
              GetParam() ? "turned" : "keystoned", worst);
  EXPECT_LE(worst, 1.0);
  EXPECT_GT(frames_in(dir / "out/calibration"), 5u);  // the session drew: crosshair, check, saved
}

INSTANTIATE_TEST_SUITE_P(KeystonedAndTurned, ScriptedCalibration, ::testing::Bool());

TEST(CalibrationAppliance, EnterButtonsHeldAtBootStartItAndBackLeavesWithoutSaving) {
  const fs::path dir = kiosk::testing::scratch_dir("calibration-held");
  const Marks m = content_marks();
  fs::create_directories(dir / "data");
  ASSERT_TRUE(save_calibration(dir / "data/calibration.toml", record_through(m, true_projector(m.board))));
  const std::string before = *read_file_text((dir / "data/calibration.toml").string());
  const std::string board =
      board_with_calibration(dir, "enter_buttons = [\"up\", \"down\"]\nfile = \"data/calibration.toml\"\n");
  // Up and down held from power-on, released; then a press moves A, and back leaves.
  write(dir / "held.toml", R"([scenario]
name = "held"
duration_s = 4
[[press]]
at_s = 0.0
line = "up"
hold_s = 0.8
[[press]]
at_s = 0.0
line = "down"
hold_s = 0.8
[[press]]
at_s = 1.2
line = "up"
hold_s = 0.1
[[press]]
at_s = 1.6
line = "back"
)");
  auto run = appliance(board, dir / "held.toml", "--frames-out " + (dir / "out").string() + " --frame-every 10");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_GT(frames_in(dir / "out/calibration"), 2u) << run.output;
  EXPECT_EQ(*read_file_text((dir / "data/calibration.toml").string()), before);
  EXPECT_NE(run.output.find("projector calibration from"), std::string::npos) << run.output;
  // Not held (only one of them): straight into the guide.
  write(dir / "one.toml",
        "[scenario]\nname = \"one\"\nduration_s = 2\n[[press]]\nat_s = 0.0\nline = \"up\"\n"
        "hold_s = 0.8\n");
  run = appliance(board, dir / "one.toml", "--frames-out " + (dir / "out-one").string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(frames_in(dir / "out-one/calibration"), 0u);
}

TEST(CalibrationAppliance, ABoardOfAnotherSizeAsksForARecalibrationInsteadOfDrawing) {
  const fs::path dir = kiosk::testing::scratch_dir("calibration-mismatch");
  const Marks m = content_marks();
  CalibrationRecord other = record_through(m, true_projector(m.board));
  other.board_width_m = 1.5, other.board_height_m = 1.0;
  fs::create_directories(dir / "data");
  ASSERT_TRUE(save_calibration(dir / "data/calibration.toml", other));
  const std::string board = board_with_calibration(dir, "file = \"data/calibration.toml\"\n");
  write(dir / "idle.toml", "[scenario]\nname = \"idle\"\nduration_s = 1.5\n");
  auto run = appliance(board, dir / "idle.toml", "--frames-out " + (dir / "out").string() + " --frame-every 15");
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_NE(run.output.find("made for a board of 1.5 x 1.0 m, the content's board is 1.2 x 0.9 m: recalibrate"),
            std::string::npos)
      << run.output;
  EXPECT_GT(frames_in(dir / "out/calibration"), 1u);  // the prompt was on the wall
  EXPECT_EQ(frames_in(dir / "out"), 1u);              // and no guide frame
  // Calibrated from the prompt (select, then the marks): the guide runs with the new file.
  const render::Homography truth = true_projector(m.board);
  Script s(0.3);
  s.select();
  place_marks(s, m, truth);
  write(dir / "recalibrate.toml", s.text(2.0));
  run = appliance(board, dir / "recalibrate.toml", "");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  auto saved = load_calibration(dir / "data/calibration.toml");
  ASSERT_TRUE(saved && saved->has_value());
  EXPECT_EQ((*saved)->board_width_m, 1.2);
  EXPECT_LE(worst_corner_error_px(**saved, m, truth), 1.0);
}

class CalibrationUpdate : public update::testing::UpdateFixture {};

TEST_F(CalibrationUpdate, ContentUpdatesKeepTheCalibrationAndAnotherBoardAsksForANewOne) {
  const Marks m = content_marks();
  const fs::path file = config_.data_dir / "calibration.toml";  // the default beside the slots
  ASSERT_TRUE(save_calibration(file, record_through(m, true_projector(m.board))));
  const std::string before = *read_file_text(file.string());
  auto args = common_args();
  args.insert(args.begin(), {"install", bundle({.version = 2})});
  std::string out;
  ASSERT_EQ(run_tool(args, &out), 0) << out;
  EXPECT_EQ(*read_file_text(file.string()), before);
  write(dir_ / "idle.toml", "[scenario]\nname = \"idle\"\nduration_s = 1.5\n");
  const std::string update_flags =
      "--update-data " + config_.data_dir.string() + " --update-key " + (dir_ / "keys/bundle.pub").string();
  auto run = appliance(kiosk::testing::kSimBoard, dir_ / "idle.toml", update_flags);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("projector calibration from " + file.string()), std::string::npos) << run.output;
  // A bundle whose board is 1.5 m wide: the calibration stays, and the box asks for a new one.
  const std::string wide =
      damaged("map.blob", map::kTagBoard,
              update::testing::edit_record<map::BoardRecord>(0, [](map::BoardRecord& b) { b.width_m = 1.5f; }));
  // (The motion blob says which board it was captured for: relabelled alike, or the installer
  // refuses the pair.)
  const std::string wide_motion =
      damaged("motion.blob", motion::kTagHeader,
              update::testing::edit_record<motion::MotionHeader>(0, [](auto& h) { h.board_width_m = 1.5f; }));
  args = common_args();
  args.insert(args.begin(), {"install", bundle({.version = 3, .motion = wide_motion, .map = wide})});
  ASSERT_EQ(run_tool(args, &out), 0) << out;
  EXPECT_EQ(*read_file_text(file.string()), before);
  run = appliance(kiosk::testing::kSimBoard, dir_ / "idle.toml", update_flags);
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_NE(run.output.find("the content's board is 1.5 x 0.9 m: recalibrate"), std::string::npos) << run.output;
  EXPECT_EQ(*read_file_text(file.string()), before);
}

}  // namespace
}  // namespace kiosk::firmware
