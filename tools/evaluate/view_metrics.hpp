// Issue 22's measures of how the guide looks to the visitor, per variant, from the ticks of
// runtime/eval's PlayerView (the appliance's report measures with the same class):
// route_occluded_share (trace ticks; median and p95 over routes of each route's mean, and over
// ticks), facing_visitor_share (ticks of talking between legs, and of greeting), and
// body_on_board_share (explain ticks).
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <vector>

#include "core/result.hpp"
#include "eval/player_view.hpp"
#include "motion/motion_database.hpp"
#include "planner/guide_player.hpp"
#include "planner/route_explanation.hpp"

namespace kiosk::evaluate {

class ViewMetrics {
 public:
  static Result<ViewMetrics> make(const motion::MotionDatabase& db, const planner::GuidePlayer& player,
                                  float visitor_eye_height_m);

  // `route` must outlive the route's ticks; `visitor` is where the visitor stands (floor).
  void begin_route(const planner::RouteExplanation& route, const Eigen::Vector3f& visitor);
  void add_tick(const planner::GuidePlayer& player);
  void end_route();
  // A tick of the greeting (the guide's "greet" state) for a visitor standing at `visitor`.
  void add_greet_tick(const planner::GuidePlayer& player, const Eigen::Vector3f& visitor);
  nlohmann::json report() const;

 private:
  explicit ViewMetrics(eval::PlayerView view) : view_(std::move(view)) {}
  void count_talk(const eval::ViewTick& t, std::size_t& ticks, std::size_t& facing);

  eval::PlayerView view_;
  const planner::RouteExplanation* route_ = nullptr;
  Eigen::Vector3f visitor_ = Eigen::Vector3f::Zero();
  std::vector<double> occluded_ticks_, occluded_routes_, chest_deg_, head_deg_;
  double route_sum_ = 0;
  std::size_t route_ticks_ = 0;
  std::size_t explain_ticks_ = 0, on_board_ticks_ = 0;
  std::size_t talk_ticks_ = 0, talk_facing_ = 0, greet_ticks_ = 0, greet_facing_ = 0;
};

}  // namespace kiosk::evaluate
