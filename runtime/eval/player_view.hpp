// The guide as the visitor sees it, one planner tick at a time: GuideView's three measures taken
// on a GuidePlayer's tick, with the tick kinds counted the same way by tools/evaluate and the
// appliance's report (firmware/report): explain ticks (a leg is current), trace ticks (a leg is
// being traced: the share of it the body hides), talk ticks (turning to the visitor between
// legs) and greet ticks. No allocation after make().
#pragma once

#include <Eigen/Core>

#include "core/result.hpp"
#include "eval/guide_view.hpp"
#include "motion/motion_database.hpp"
#include "planner/guide_player.hpp"
#include "planner/route_explanation.hpp"

namespace kiosk::eval {

struct ViewTick {
  bool explaining = false;  // a leg of `route` is current
  bool on_board = false;    // explaining, and the torso's projection overlaps the board
  bool tracing = false;     // a leg is traced: occluded_share holds the share hidden
  float occluded_share = 0.0f;
  bool talking = false;                     // between legs (the approach to leg 1 or later) or greeting
  bool facing = false;                      // talking, and chest and head turned to the visitor's face
  float chest_deg = 0.0f, head_deg = 0.0f;  // set when talking
};

class PlayerView {
 public:
  // The board and skeleton of `db`, the pointing arm of `player`; the visitor's eyes at
  // `visitor_eye_height_m` above where they stand.
  static Result<PlayerView> make(const motion::MotionDatabase& db, const planner::GuidePlayer& player,
                                 float visitor_eye_height_m);

  // `route`: the route being explained, or nullptr; `greeting`: the guide is greeting.
  ViewTick measure(const planner::TickOutput& out, const planner::RouteExplanation* route, bool greeting,
                   const Eigen::Vector3f& visitor_floor);

 private:
  PlayerView(GuideView view, float eye_m) : view_(std::move(view)), eye_m_(eye_m) {}
  GuideView view_;
  float eye_m_;
};

}  // namespace kiosk::eval
