#include "view_metrics.hpp"

#include "metrics.hpp"

namespace kiosk::evaluate {

Result<ViewMetrics> ViewMetrics::make(const motion::MotionDatabase& db, const planner::GuidePlayer& player,
                                      float visitor_eye_height_m) {
  auto view = eval::PlayerView::make(db, player, visitor_eye_height_m);
  if (!view) return view.error();
  return ViewMetrics(std::move(*view));
}

void ViewMetrics::begin_route(const planner::RouteExplanation& route, const Eigen::Vector3f& visitor) {
  route_ = &route;
  visitor_ = visitor;
  route_sum_ = 0;
  route_ticks_ = 0;
}

void ViewMetrics::count_talk(const eval::ViewTick& t, std::size_t& ticks, std::size_t& facing) {
  if (!t.talking) return;
  ++ticks;
  if (t.facing) ++facing;
  chest_deg_.push_back(t.chest_deg);
  head_deg_.push_back(t.head_deg);
}

void ViewMetrics::add_tick(const planner::GuidePlayer& player) {
  const eval::ViewTick t = view_.measure(player.output(), route_, false, visitor_);
  if (!t.explaining) return;
  ++explain_ticks_;
  if (t.on_board) ++on_board_ticks_;
  count_talk(t, talk_ticks_, talk_facing_);
  if (!t.tracing) return;
  occluded_ticks_.push_back(t.occluded_share);
  route_sum_ += t.occluded_share;
  ++route_ticks_;
}

void ViewMetrics::end_route() {
  if (route_ticks_ > 0) occluded_routes_.push_back(route_sum_ / static_cast<double>(route_ticks_));
  route_ = nullptr;
}

void ViewMetrics::add_greet_tick(const planner::GuidePlayer& player, const Eigen::Vector3f& visitor) {
  count_talk(view_.measure(player.output(), nullptr, true, visitor), greet_ticks_, greet_facing_);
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
