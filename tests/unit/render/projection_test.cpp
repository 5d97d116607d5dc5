#include "render/projection.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <glm/gtc/type_ptr.hpp>

#include <cmath>
#include <limits>

namespace kiosk::render {
namespace {

ProjectorCalibration keystoned() {
  ProjectorCalibration c;
  c.width_px = 1920;
  c.height_px = 1080;
  c.board_corners_px = {Eigen::Vector2d(700, 860), Eigen::Vector2d(1330, 840), Eigen::Vector2d(1300, 380),
                        Eigen::Vector2d(720, 350)};
  return c;
}

TEST(Homography, MapsEachBoardCornerOntoItsCalibratedPixel) {
  const BoardGeometry board;
  const ProjectorCalibration c = keystoned();
  auto h = solve_board_homography(board, c);
  ASSERT_TRUE(h) << h.error().message;
  const auto wall = board.corners_wall_m();
  for (int i = 0; i < 4; ++i) EXPECT_LT((h->to_px(wall[i]) - c.board_corners_px[i]).norm(), 1e-6) << "corner " << i;
}

TEST(Homography, ToWallInvertsToPx) {
  auto h = solve_board_homography(BoardGeometry{}, keystoned());
  ASSERT_TRUE(h);
  const Eigen::Vector2d p(0.37, 1.21);
  EXPECT_LT((h->to_wall(h->to_px(p)) - p).norm(), 1e-9);
}

TEST(Homography, ClipMatrixAgreesWithPixelMapping) {
  auto h = solve_board_homography(BoardGeometry{}, keystoned());
  ASSERT_TRUE(h);
  const auto m = h->wall_to_clip(1920, 1080);
  const Eigen::Map<const Eigen::Matrix4f> clip(glm::value_ptr(m));  // both column-major
  for (const Eigen::Vector3f& p : {Eigen::Vector3f(0.2f, 1.0f, 0.3f), Eigen::Vector3f(1.1f, 1.7f, 0.0f)}) {
    const Eigen::Vector4f c = clip * p.homogeneous();
    const Eigen::Vector2d px((c.x() / c.w() + 1) * 960.0, (1 - c.y() / c.w()) * 540.0);
    EXPECT_LT((px - h->to_px(p.head<2>().cast<double>())).norm(), 0.01);
  }
}

TEST(Homography, NearerTheViewerIsSmallerDepth) {
  auto h = solve_board_homography(BoardGeometry{}, keystoned());
  ASSERT_TRUE(h);
  const auto m = h->wall_to_clip(1920, 1080);
  const Eigen::Map<const Eigen::Matrix4f> clip(glm::value_ptr(m));  // both column-major
  const Eigen::Vector4f wall = clip * Eigen::Vector4f(0.5f, 1.2f, 0.0f, 1);
  const Eigen::Vector4f near = clip * Eigen::Vector4f(0.5f, 1.2f, 0.5f, 1);
  EXPECT_LT(near.z() / near.w(), wall.z() / wall.w());
}

TEST(Homography, DefaultStageIsNotMirroredAndAFlippedOneIs) {
  const BoardGeometry board;
  auto h = solve_board_homography(board, default_stage_calibration(board, 1920, 1080));
  ASSERT_TRUE(h);
  EXPECT_FALSE(h->mirrored());
  ProjectorCalibration flipped = keystoned();
  for (auto& p : flipped.board_corners_px) p.x() = 1920 - p.x();
  auto m = solve_board_homography(board, flipped);
  ASSERT_TRUE(m) << m.error().message;
  EXPECT_TRUE(m->mirrored());
}

TEST(Homography, DefaultStageKeepsMetresSquareAndTheFloorAtTheBottom) {
  const BoardGeometry board;
  auto h = solve_board_homography(board, default_stage_calibration(board, 1920, 1080));
  ASSERT_TRUE(h);
  EXPECT_NEAR(h->to_px(Eigen::Vector2d(0.6, 0.0)).y(), 1080.0, 1.0);
  const double px_per_m_x = (h->to_px({1, 1}) - h->to_px({0, 1})).norm();
  const double px_per_m_y = (h->to_px({0, 2}) - h->to_px({0, 1})).norm();
  EXPECT_NEAR(px_per_m_x, px_per_m_y, 1e-6);
}

void expect_refused(ProjectorCalibration c, const char* words) {
  auto h = solve_board_homography(BoardGeometry{}, c);
  ASSERT_FALSE(h);
  EXPECT_NE(h.error().message.find(words), std::string::npos) << h.error().message;
}

TEST(Calibration, RefusesThreeCornersOnALine) {
  ProjectorCalibration c = keystoned();
  c.board_corners_px[1] = (c.board_corners_px[0] + c.board_corners_px[2]) / 2;
  expect_refused(c, "lie on one line");
}

TEST(Calibration, RefusesTwoCornersOnOnePixel) {
  ProjectorCalibration c = keystoned();
  c.board_corners_px[3] = c.board_corners_px[2];
  expect_refused(c, "same pixel");
}

TEST(Calibration, RefusesCornersOutOfOrder) {
  ProjectorCalibration c = keystoned();
  std::swap(c.board_corners_px[2], c.board_corners_px[3]);  // a bow tie
  expect_refused(c, "convex quad");
}

TEST(Calibration, RefusesNonFiniteCorners) {
  ProjectorCalibration c = keystoned();
  c.board_corners_px[0].x() = std::numeric_limits<double>::quiet_NaN();
  expect_refused(c, "not a finite number");
}

TEST(Calibration, RefusesAnEmptyImage) {
  ProjectorCalibration c = keystoned();
  c.width_px = 0;
  expect_refused(c, "not positive");
}

}  // namespace
}  // namespace kiosk::render
