// What a route preview is about, loaded and checked once: the motion blob and the map (made
// for the same board), the two ends resolved as `route` resolves them ("here", an id, a name
// or alias in English or Japanese), the route's legs with their sentences, and the planner's
// board segments (leg ends off the board clamped onto it, and counted).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/result.hpp"
#include "map/legs.hpp"
#include "map/map_view.hpp"
#include "motion/motion_database.hpp"
#include "planner/route_segments.hpp"

namespace kiosk::preview {

struct RouteContent {
  motion::MotionDatabase motion;
  map::MapFile map;
  std::uint32_t from_dest = map::kNone;  // kNone: from "you are here"
  std::uint32_t to_dest = map::kNone;
  std::vector<map::Leg> legs;
  planner::RouteSegments segments;

  std::string from_name() const;  // English names ("You are here" for the kiosk)
  std::string to_name() const;
};

// Errors name the file or the destination that was not found.
Result<RouteContent> load_route(const std::string& motion_path, const std::string& map_path,
                                const std::string& from, const std::string& to);

}  // namespace kiosk::preview
