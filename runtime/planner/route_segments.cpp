#include "planner/route_segments.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace kiosk::planner {
namespace {

std::string board_text(float w, float h, float lower) {
  char text[96];
  std::snprintf(text, sizeof text, "%.3f m x %.3f m, lower edge at %.3f m", w, h, lower);
  return text;
}

Eigen::Vector2f to_board(const map::WorldPoint& p, const map::BoardRecord& board, std::size_t& clamped) {
  Eigen::Vector2f uv(p.x_m, p.y_m - board.lower_edge_m);
  Eigen::Vector2f inside(std::clamp(uv.x(), 0.0f, board.width_m), std::clamp(uv.y(), 0.0f, board.height_m));
  if (!uv.allFinite()) inside = Eigen::Vector2f(board.width_m / 2, board.height_m / 2);
  if (!(inside == uv)) ++clamped;
  return inside;
}

}  // namespace

Status check_same_board(const map::MapView& map, const motion::MotionDatabase& motion) {
  const map::BoardRecord& b = map.board();
  motion::BoardSize m = motion.board();
  bool same = std::abs(b.width_m - m.width_m) <= 0.01f && std::abs(b.height_m - m.height_m) <= 0.01f &&
              std::abs(b.lower_edge_m - m.lower_edge_m) <= 0.01f;
  if (same) return {};
  return make_error(motion.name() + " was captured for a board of " +
                    board_text(m.width_m, m.height_m, m.lower_edge_m) + ", but " + map.name() + " is for " +
                    board_text(b.width_m, b.height_m, b.lower_edge_m) + ": the guide would point beside the map");
}

void route_segments(std::span<const map::Leg> legs, const map::BoardRecord& board, RouteSegments& out) {
  out.segments.clear();
  out.clamped_points = 0;
  for (const map::Leg& leg : legs)
    out.segments.push_back(
        {to_board(leg.start_m, board, out.clamped_points), to_board(leg.end_m, board, out.clamped_points)});
}

float progress_along(const map::Leg& leg, const Eigen::Vector3f& p) {
  const Eigen::Vector2f a(leg.start_m.x_m, leg.start_m.y_m), b(leg.end_m.x_m, leg.end_m.y_m);
  const Eigen::Vector2f d = b - a;
  const float len2 = d.squaredNorm();
  if (len2 < 1e-12f) return 1.0f;
  return std::clamp((p.head<2>() - a).dot(d) / len2, 0.0f, 1.0f);
}

float distance_to_leg(const map::Leg& leg, const Eigen::Vector3f& p) {
  const Eigen::Vector3f a(leg.start_m.x_m, leg.start_m.y_m, 0), b(leg.end_m.x_m, leg.end_m.y_m, 0);
  return (p - (a + progress_along(leg, p) * (b - a))).norm();
}

}  // namespace kiosk::planner
