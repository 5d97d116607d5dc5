// From the map's legs (world frame, on the wall plane) to the planner's board segments, with the
// checks that keep a map and a motion blob honest with each other: both must be made for the
// same board (size and height), and a leg point off the board is clamped onto its edge and
// counted, so the caller can say so.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <span>
#include <vector>

#include "core/result.hpp"
#include "map/legs.hpp"
#include "map/map_view.hpp"
#include "motion/motion_database.hpp"
#include "planner/segment.hpp"

namespace kiosk::planner {

struct RouteSegments {
  std::vector<BoardSegment> segments;
  std::size_t clamped_points = 0;  // leg ends that lay off the board and were moved onto it
};

// Fails when the boards differ by more than 1 cm in width, height or lower edge.
Status check_same_board(const map::MapView& map, const motion::MotionDatabase& motion);

// `out` is overwritten (capacity kept).
void route_segments(std::span<const map::Leg> legs, const map::BoardRecord& board, RouteSegments& out);

// Parameter in [0, 1] of the point of `leg` (on the wall) nearest to `p`'s (x, y): how far a
// fingertip or target at p has got along the leg.
float progress_along(const map::Leg& leg, const Eigen::Vector3f& p);
// 3-D distance from `p` to `leg` (on the wall plane z = 0), metres.
float distance_to_leg(const map::Leg& leg, const Eigen::Vector3f& p);

}  // namespace kiosk::planner
