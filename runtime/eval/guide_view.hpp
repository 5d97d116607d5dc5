// Issue 22's three measures, one tick at a time, for any user of the guide's pose (evaluate,
// the appliance's report): how much of the route being explained the body hides, whether the
// torso is in front of the board, whether the guide faces the visitor. Plain inputs only (a
// skeleton, the tick's model positions and rotations in the world frame, wall points), so it
// knows nothing of the planner. Allocates in make() only.
//
//   auto view = GuideView::make(skeleton, elbow, board_lo, board_hi);
//   each tick: view->set_pose(positions, rotations);
//              view->route_occluded_share(leg_polyline, {here, destination});  // trace ticks
//              view->body_on_board();                                          // explain ticks
//              view->faces(visitor_head);                                      // talk, greet ticks
#pragma once

#include <Eigen/Core>
#include <span>
#include <vector>

#include "core/result.hpp"
#include "eval/body_projection.hpp"
#include "eval/facing.hpp"
#include "skeleton/skeleton.hpp"

namespace kiosk::eval {

struct ViewSettings {
  float route_sample_spacing_m = 0.01f;                              // along the drawn leg
  float marker_radius_m = 0.026f;                                    // the overlay's markers (render::OverlayStyle)
  Eigen::Vector3f projection_direction = Eigen::Vector3f(0, 0, -1);  // the renderer's: orthographic onto the wall
  FacingLimits facing;
  std::size_t max_samples = 4096;  // the spacing widens for a leg longer than this many samples
};

class GuideView {
 public:
  // `pointing_elbow`: the pointing arm's elbow (its forearm and hand never count as hiding the
  // route). The board is the rectangle [board_lo, board_hi] on the wall (metres).
  static Result<GuideView> make(const Skeleton& skeleton, int pointing_elbow, const Eigen::Vector2f& board_lo,
                                const Eigen::Vector2f& board_hi, ViewSettings settings = {});

  void set_pose(std::span<const Eigen::Vector3f> model_positions, std::span<const Eigen::Quaternionf> model_rotations);
  // Share of the drawn leg's samples and of the markers' discs that the body covers.
  float route_occluded_share(std::span<const Eigen::Vector3f> leg_polyline_world,
                             std::span<const Eigen::Vector3f> markers_world);
  bool body_on_board() const;
  bool faces(const Eigen::Vector3f& visitor_head_world) const;
  // What faces() compares with its limits (degrees).
  float chest_angle_deg(const Eigen::Vector3f& visitor_head_world) const;
  float head_angle_deg(const Eigen::Vector3f& visitor_head_world) const;

  const BodyProjection& body() const { return body_; }

 private:
  GuideView(BodyProjection body, BodyFacing facing, ViewSettings settings)
      : body_(std::move(body)), facing_(facing), settings_(settings) {}
  BodyProjection body_;
  BodyFacing facing_;
  ViewSettings settings_;
  Eigen::Vector2f board_lo_ = Eigen::Vector2f::Zero(), board_hi_ = Eigen::Vector2f::Zero();
  std::span<const Eigen::Vector3f> positions_;
  std::span<const Eigen::Quaternionf> rotations_;
  std::vector<Eigen::Vector2f> samples_;
};

}  // namespace kiosk::eval
