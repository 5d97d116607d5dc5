#include "render/overlays.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace kiosk::render {
namespace {

TEST(PolylineReveal, FractionWalksAlongTheLengthNotThePointCount) {
  const std::vector<Eigen::Vector3f> p{{0, 1, 0}, {0.1f, 1, 0}, {0.1f, 1.3f, 0}};  // 0.1 + 0.3
  EXPECT_TRUE(polyline_point_at(p, 0.0f).isApprox(Eigen::Vector2f(0, 1)));
  EXPECT_TRUE(polyline_point_at(p, 0.25f).isApprox(Eigen::Vector2f(0.1f, 1)));
  EXPECT_TRUE(polyline_point_at(p, 0.5f).isApprox(Eigen::Vector2f(0.1f, 1.1f)));
  EXPECT_TRUE(polyline_point_at(p, 1.0f).isApprox(Eigen::Vector2f(0.1f, 1.3f)));
}

TEST(PolylineReveal, ClampsOutOfRangeFractions) {
  const std::vector<Eigen::Vector3f> p{{0, 1, 0}, {1, 1, 0}};
  EXPECT_TRUE(polyline_point_at(p, -1.0f).isApprox(Eigen::Vector2f(0, 1)));
  EXPECT_TRUE(polyline_point_at(p, 2.0f).isApprox(Eigen::Vector2f(1, 1)));
}

TEST(OverlayLayout, DefaultPutsTheListLeftOfTheBoardAndSubtitlesBelowIt) {
  const BoardGeometry board;
  const OverlayLayout l = default_overlay_layout(board);
  EXPECT_LT(l.list_top_left_wall_m.x() + l.list_width_m, 0.0f);
  EXPECT_LT(l.subtitle_centre_wall_m.y(), 0.9f);
  EXPECT_FLOAT_EQ(l.subtitle_centre_wall_m.x(), 0.6f);
}

}  // namespace
}  // namespace kiosk::render
