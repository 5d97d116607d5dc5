// The evaluation's test cases: routes between random pairs of the map's destinations (the
// first from "you are here") and visitor positions in front of the board, both from a seed.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "core/result.hpp"
#include "map/map_view.hpp"
#include "planner/route_explanation.hpp"

namespace kiosk::evaluate {

struct RouteCase {
  std::string from, to;  // destination ids ("here" for you-are-here)
  planner::RouteExplanation route;
};

// N routes with at least one leg each.
Result<std::vector<RouteCase>> make_routes(const map::MapView& map, int count, std::uint64_t seed);
// K visitor floor positions (y = 0): left, centre and right of the board, 0.8–2.5 m out.
std::vector<Eigen::Vector3f> make_visitors(const map::MapView& map, int count, std::uint64_t seed);

}  // namespace kiosk::evaluate
