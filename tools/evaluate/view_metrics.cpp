#include "view_metrics.hpp"

#include <array>

#include "metrics.hpp"

namespace kiosk::evaluate {

Result<ViewMetrics> ViewMetrics::make(const motion::MotionDatabase& db, const planner::ArmChain& arm,
                                      float visitor_eye_height_m) {
  const motion::BoardSize& b = db.board();
  Eigen::Vector2f lo(0, b.lower_edge_m), hi(b.width_m, b.lower_edge_m + b.height_m);
  auto view = eval::GuideView::make(db.skeleton(), arm.joints[arm.shoulder_index + 1], lo, hi);
  if (!view) return make_error(db.name() + ": " + view.error().message);
  return ViewMetrics(std::move(*view), visitor_eye_height_m);
}

void ViewMetrics::begin_route(const planner::RouteExplanation& route, const Eigen::Vector3f& visitor) {
  route_ = &route;
  visitor_ = visitor;
  route_sum_ = 0;
  route_ticks_ = 0;
}

void ViewMetrics::add_tick(const planner::GuidePlayer& player) {
  const planner::TickOutput& out = player.output();
  if (route_ == nullptr || out.leg < 0) return;  // not explaining
  view_.set_pose(out.model_positions_m, out.model_rotations);
  ++explain_ticks_;
  if (view_.body_on_board()) ++on_board_ticks_;
  if (out.phase == planner::Phase::kApproach && out.leg >= 1) {
    // Between legs: the guide turns to the visitor and says the next leg.
    ++talk_ticks_;
    if (faces(visitor_)) ++talk_facing_;
  }
  std::size_t leg = static_cast<std::size_t>(out.leg);
  if (out.phase != planner::Phase::kTrace || leg + 1 >= route_->polyline.size()) return;
  std::array<Eigen::Vector3f, 2> markers{route_->here_world, route_->to_marker_world};
  std::span<const Eigen::Vector3f> drawn(route_->polyline.data() + leg, 2);
  double share = view_.route_occluded_share(drawn, markers);
  occluded_ticks_.push_back(share);
  route_sum_ += share;
  ++route_ticks_;
}

void ViewMetrics::end_route() {
  if (route_ticks_ > 0) occluded_routes_.push_back(route_sum_ / static_cast<double>(route_ticks_));
  route_ = nullptr;
}

void ViewMetrics::add_greet_tick(const planner::GuidePlayer& player, const Eigen::Vector3f& visitor) {
  const planner::TickOutput& out = player.output();
  view_.set_pose(out.model_positions_m, out.model_rotations);
  ++greet_ticks_;
  if (faces(visitor)) ++greet_facing_;
}

bool ViewMetrics::faces(const Eigen::Vector3f& visitor) {
  chest_deg_.push_back(view_.chest_angle_deg(head_of(visitor)));
  head_deg_.push_back(view_.head_angle_deg(head_of(visitor)));
  return view_.faces(head_of(visitor));
}

nlohmann::json ViewMetrics::report() const {
  auto share = [](std::size_t n, std::size_t d) { return d ? double(n) / double(d) : 0.0; };
  Percentiles routes = percentiles(occluded_routes_), ticks = percentiles(occluded_ticks_);
  return {
      {"route_occluded_share",
       {{"median", routes.median},
        {"p95", routes.p95},
        {"max", routes.max},
        {"ticks", {{"median", ticks.median}, {"p95", ticks.p95}}},
        {"routes", occluded_routes_.size()}}},
      {"facing_visitor_share",
       {{"all", share(talk_facing_ + greet_facing_, talk_ticks_ + greet_ticks_)},
        {"between_legs", share(talk_facing_, talk_ticks_)},
        {"greet", share(greet_facing_, greet_ticks_)},
        {"ticks", talk_ticks_ + greet_ticks_},
        {"between_legs_ticks", talk_ticks_},
        {"chest_angle_deg", {{"median", percentiles(chest_deg_).median}, {"p95", percentiles(chest_deg_).p95}}},
        {"head_angle_deg", {{"median", percentiles(head_deg_).median}, {"p95", percentiles(head_deg_).p95}}}}},
      {"body_on_board_share", share(on_board_ticks_, explain_ticks_)},
  };
}

}  // namespace kiosk::evaluate
