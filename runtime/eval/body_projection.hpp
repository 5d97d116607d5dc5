// The guide's body as the visitor sees it against the printed map, without rendering: each
// bone of the mannequin as a round capsule (runtime/render/body_parts.hpp's thickness), projected
// along a direction onto the wall plane z = 0 (the renderer's projection is orthographic along
// −z, where a capsule's shadow is exactly a stadium: a segment with the capsule's radius).
//
//   auto body = BodyProjection::make(skeleton, elbow);    // once (allocates)
//   body.project(tick.model_positions_m);                  // per tick, no allocation
//   body.covered_share(route_samples);                     // route_occluded_share's tick value
//   body.torso_overlaps(board_min, board_max);             // body_on_board_share's tick value
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "core/result.hpp"
#include "skeleton/skeleton.hpp"

namespace kiosk::eval {

// A capsule's shadow on the wall: the points within radius_m of the segment a–b (wall metres).
struct Stadium {
  Eigen::Vector2f a = Eigen::Vector2f::Zero(), b = Eigen::Vector2f::Zero();
  float radius_m = 0;
};

// Where `p` lands on the wall plane z = 0 when moved along `direction` (any direction with a
// z component; the renderer's is (0, 0, −1)).
Eigen::Vector2f project_onto_wall(const Eigen::Vector3f& p, const Eigen::Vector3f& direction);
bool covers(const Stadium& s, const Eigen::Vector2f& point);
// Whether the stadium and the axis-aligned rectangle [lo, hi] share a point.
bool overlaps(const Stadium& s, const Eigen::Vector2f& lo, const Eigen::Vector2f& hi);

class BodyProjection {
 public:
  // `pointing_elbow`: the pointing arm's elbow; the bones below it (forearm, hand, finger) are
  // the arm that must reach the route, so they never count as covering it. −1: none excepted.
  // Errors: an invalid skeleton, or one whose rest pose is not a standing figure in metres.
  static Result<BodyProjection> make(const Skeleton& skeleton, int pointing_elbow);

  // The pose's capsules on the wall (model positions in the world frame, metres).
  void project(std::span<const Eigen::Vector3f> model_positions,
               const Eigen::Vector3f& direction = Eigen::Vector3f(0, 0, -1));
  // Share of `points` (wall metres) under any projected capsule but the excepted arm; 0 for none.
  float covered_share(std::span<const Eigen::Vector2f> points) const;
  // Whether a torso capsule (pelvis, spine, chest) overlaps the rectangle [lo, hi].
  bool torso_overlaps(const Eigen::Vector2f& lo, const Eigen::Vector2f& hi) const;

  struct Bone {
    int parent = 0, child = 0;
    float radius_m = 0;
    bool torso = false, excepted = false;
  };
  std::span<const Bone> bones() const { return bones_; }

 private:
  std::vector<Bone> bones_;
  std::vector<Stadium> projected_;
};

// Appends samples of a wall polyline (world points, x and y used) every `spacing_m`, both ends
// included, and of a disc (its centre and two rings) to `out`.
void sample_polyline(std::span<const Eigen::Vector3f> polyline, float spacing_m, std::vector<Eigen::Vector2f>& out);
void sample_disc(const Eigen::Vector2f& centre, float radius_m, std::vector<Eigen::Vector2f>& out);

}  // namespace kiosk::eval
