// What a route preview is about, loaded and checked once: the motion blob and the map (made
// for the same board), the two ends resolved as `route` resolves them ("here", an id, a name
// or alias in English or Japanese), and the route explained as every user of it reads it
// (planner::RouteExplanation: legs with their sentences, board segments, polyline, markers).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/result.hpp"
#include "map/legs.hpp"
#include "map/map_view.hpp"
#include "motion/motion_database.hpp"
#include "planner/route_explanation.hpp"

namespace kiosk::preview {

struct RouteContent {
  motion::MotionDatabase motion;
  map::MapFile map;
  planner::RouteExplanation route;  // route.from is kNone: from "you are here"

  std::string from_name() const;  // English names ("You are here" for the kiosk)
  std::string to_name() const;
};

// Errors name the file or the destination that was not found.
Result<RouteContent> load_route(const std::string& motion_path, const std::string& map_path, const std::string& from,
                                const std::string& to);

}  // namespace kiosk::preview
