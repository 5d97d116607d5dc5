#include "eval/player_view.hpp"

#include <array>
#include <span>

namespace kiosk::eval {

Result<PlayerView> PlayerView::make(const motion::MotionDatabase& db, const planner::GuidePlayer& player,
                                    float visitor_eye_height_m) {
  const motion::BoardSize& b = db.board();
  const Eigen::Vector2f lo(0, b.lower_edge_m), hi(b.width_m, b.lower_edge_m + b.height_m);
  const planner::ArmChain& arm = player.arm();
  auto view = GuideView::make(db.skeleton(), arm.joints[arm.shoulder_index + 1], lo, hi);
  if (!view) return make_error(db.name() + ": " + view.error().message);
  return PlayerView(std::move(*view), visitor_eye_height_m);
}

ViewTick PlayerView::measure(const planner::TickOutput& out, const planner::RouteExplanation* route, bool greeting,
                             const Eigen::Vector3f& visitor_floor) {
  ViewTick t;
  t.explaining = route != nullptr && out.leg >= 0;
  if (!t.explaining && !greeting) return t;
  view_.set_pose(out.model_positions_m, out.model_rotations);
  if (t.explaining) {
    t.on_board = view_.body_on_board();
    const auto leg = static_cast<std::size_t>(out.leg);
    t.tracing = out.phase == planner::Phase::kTrace && leg + 1 < route->polyline.size();
    if (t.tracing) {
      const std::array<Eigen::Vector3f, 2> markers{route->here_world, route->to_marker_world};
      t.occluded_share = view_.route_occluded_share(std::span(route->polyline.data() + leg, 2), markers);
    }
  }
  // Between legs the guide turns to the visitor and says the next one.
  t.talking = greeting || (t.explaining && out.phase == planner::Phase::kApproach && out.leg >= 1);
  if (t.talking) {
    const Eigen::Vector3f head(visitor_floor.x(), eye_m_, visitor_floor.z());
    t.facing = view_.faces(head);
    t.chest_deg = view_.chest_angle_deg(head);
    t.head_deg = view_.head_angle_deg(head);
  }
  return t;
}

}  // namespace kiosk::eval
