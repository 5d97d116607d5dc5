// The default content the build makes (build/data/motion.blob, build/data/map.blob), opened
// once for the planner's tests and benchmarks.
#pragma once

#include <string>
#include <vector>

#include "map/legs.hpp"
#include "map/map_view.hpp"
#include "map/route_finder.hpp"
#include "motion/motion_database.hpp"
#include "planner/route_segments.hpp"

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
  const map::MapView& map = default_content().map.view();
  map::RouteFinder finder(map);
  map::Route route;
  std::vector<map::Leg> legs;
  if (!finder.find(map.here_node(), map.destinations()[index].node, route)) return {};
  if (!map::LegBuilder().build(map, route, map::kNone, index, legs)) return {};
  planner::RouteSegments segments;
  planner::route_segments(legs, map.board(), segments);
  return segments.segments;
}

}  // namespace kiosk::testing
