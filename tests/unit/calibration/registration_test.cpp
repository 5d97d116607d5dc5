// The homography through four registration marks (runtime/render/registration.*) and the marks'
// printed names (runtime/map/registration_names.*).
#include <gtest/gtest.h>

#include "map/registration_names.hpp"
#include "render/registration.hpp"

namespace kiosk::render {
namespace {

// A keystoned, slightly turned projector: board corners somewhere off the default framing.
Homography truth(const BoardGeometry& board) {
  ProjectorCalibration c = default_stage_calibration(board, 1920, 1080);
  const Eigen::Vector2d push[4] = {{-41, 23}, {37, 12}, {18, -44}, {-26, -9}};
  for (int i = 0; i < 4; ++i) c.board_corners_px[i] += push[i];
  return *solve_board_homography(board, c);
}

std::array<PlacedMark, 4> marks_through(const Homography& h, const BoardGeometry& board) {
  const char* names[4] = {"A lower-left", "B lower-right", "C upper-right", "D upper-left"};
  const Eigen::Vector2d uv[4] = {{0.02, 0.02}, {1.18, 0.02}, {1.18, 0.88}, {0.02, 0.88}};
  std::array<PlacedMark, 4> m;
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector2d wall = board.lower_left_wall_m + uv[i];
    m[i] = {names[i], wall, h.to_px(wall)};
  }
  return m;
}

TEST(Registration, FourInsetMarksGiveTheBoardCornersExactly) {
  const BoardGeometry board;
  const Homography h = truth(board);
  auto c = calibration_from_marks(board, marks_through(h, board), 1920, 1080);
  ASSERT_TRUE(c) << c.error().message;
  const auto corners = board.corners_wall_m();
  for (int i = 0; i < 4; ++i) EXPECT_NEAR((c->board_corners_px[i] - h.to_px(corners[i])).norm(), 0, 1e-6);
}

TEST(Registration, DegenerateOrSwappedMarksAreRefusedByName) {
  const BoardGeometry board;
  const Homography h = truth(board);
  auto refusal = [&](auto change) {
    auto m = marks_through(h, board);
    change(m);
    auto c = calibration_from_marks(board, m, 1920, 1080);
    return c ? std::string("(solved)") : c.error().message;
  };
  EXPECT_EQ(refusal([](auto&) {}), "(solved)");
  EXPECT_EQ(refusal([](auto& m) { m[2].px = m[1].px; }),
            "calibration: marks B lower-right and C upper-right fall on the same spot in the projector image");
  EXPECT_EQ(refusal([](auto& m) { m[2].px = m[1].px + 2 * (m[1].px - m[0].px); }),
            "calibration: marks A lower-left, B lower-right and C upper-right lie on one line in the projector "
            "image (degenerate)");
  EXPECT_NE(refusal([](auto& m) { std::swap(m[1].px, m[2].px); }).find("do not go round a convex quad"),
            std::string::npos);
  EXPECT_NE(refusal([](auto& m) { m[0].px.x() = NAN; }).find("mark A lower-left is not a finite number"),
            std::string::npos);
}

TEST(Registration, ARearProjectionMirrorIsFine) {
  const BoardGeometry board;
  auto m = marks_through(truth(board), board);
  for (auto& mark : m) mark.px.x() = 1920 - mark.px.x();
  auto c = calibration_from_marks(board, m, 1920, 1080);
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_TRUE(solve_board_homography(board, *c)->mirrored());
}

TEST(RegistrationNames, LettersAndPlacesOfThePostersMarks) {
  const map::RegistrationMark marks[5] = {
      {0.02f, 0.02f}, {1.18f, 0.02f}, {1.18f, 0.88f}, {0.02f, 0.88f}, {0.72f, 0.88f}};
  EXPECT_EQ(map::registration_mark_name(0, marks[0], 1.2f, 0.9f), "A lower-left");
  EXPECT_EQ(map::registration_mark_name(2, marks[2], 1.2f, 0.9f), "C upper-right");
  EXPECT_EQ(map::registration_mark_name(4, marks[4], 1.2f, 0.9f), "E top");
  EXPECT_EQ(map::registration_mark_name(30, {0.6f, 0.45f}, 1.2f, 0.9f), "M31 centre");
  // The four nearest the corners, whatever the order in the blob.
  const map::RegistrationMark shuffled[5] = {marks[4], marks[2], marks[0], marks[3], marks[1]};
  auto c = map::corner_registration_marks(shuffled, 1.2f, 0.9f);
  ASSERT_TRUE(c);
  EXPECT_EQ(*c, (std::array<std::size_t, 4>{2, 4, 1, 3}));
  EXPECT_FALSE(map::corner_registration_marks(std::span(marks, 3), 1.2f, 0.9f));
}

}  // namespace
}  // namespace kiosk::render
