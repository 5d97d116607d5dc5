// The default content the build makes (build/data/motion.blob, build/data/map.blob), opened
// once for the planner's tests and benchmarks.
#pragma once

#include <string>
#include <vector>

#include "map/map_view.hpp"
#include "motion/motion_database.hpp"
#include "planner/route_explanation.hpp"

namespace kiosk::testing {

struct DefaultContent {
  motion::MotionDatabase motion;
  map::MapFile map;
};

inline const DefaultContent& default_content() {
  static DefaultContent content{
      motion::MotionDatabase::open_file(std::string(KIOSK_BUILD_DIR) + "/data/motion.blob").value(),
      map::MapFile::open(std::string(KIOSK_BUILD_DIR) + "/data/map.blob").value()};
  return content;
}

// The legs from "you are here" to destination `index` of the default map, as board segments.
inline std::vector<planner::BoardSegment> route_to(std::uint32_t index) {
  planner::RouteExplanation route;
  if (!planner::explain_route(default_content().map.view(), map::kNone, index, route)) return {};
  return route.segments.segments;
}

}  // namespace kiosk::testing
