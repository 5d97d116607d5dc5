// The content the appliance runs on, loaded and checked once at boot: the motion blob and the
// map blob from the content directory (both mapped and fully validated, and made for the same
// board), and every route the box can explain, planned up front as a RouteExplanation
// (runtime/planner): from "you are here" to each destination. A choice in a tick is then a
// lookup, never a search or an allocation.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/result.hpp"
#include "map/map_view.hpp"
#include "motion/motion_database.hpp"
#include "planner/route_explanation.hpp"

namespace kiosk::firmware {

struct Content {
  motion::MotionDatabase motion;
  map::MapFile map;
  std::vector<planner::RouteExplanation> routes;  // one per destination, by destination index
  std::vector<std::string> names_en;              // display names, by destination index
  std::vector<std::string> names_ja;
  std::filesystem::path poster_png;  // empty when the content has none
};

// Opens DIR/motion.blob and DIR/map.blob (and notes DIR/poster.png when present).
Result<Content> load_content(const std::filesystem::path& dir);

}  // namespace kiosk::firmware
