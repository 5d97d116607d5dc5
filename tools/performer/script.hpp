// The session script: what the guide does in one take, state by state (idle, greet, listen,
// explain, point-space, farewell), with the map explanation built from a random route on the
// board: point at "you are here", trace each leg with the fingertip on the board, pause at
// turns, glance at the visitor, step when the next point is beyond comfortable reach.
#pragma once

#include <cstdint>

#include "performer/plan.hpp"

namespace kiosk::performer {

struct BoardGeometry {
  double width_m = 1.2, height_m = 0.9, lower_edge_m = 0.9;  // DESIGN.md §5 default board
  Vec3 to_world(double u, double v, double off_m = 0) const { return {u, lower_edge_m + v, off_m}; }
};

struct TakeRequest {
  std::string name;
  int index = 0;            // take number in the session (0-based), picks the visitor's side
  double explain_s = 27.7;  // length of the explain state
  std::uint64_t seed = 1;
};

TakePlan plan_take(const Body& body, const BoardGeometry& board, const TakeRequest& request);

}  // namespace kiosk::performer
