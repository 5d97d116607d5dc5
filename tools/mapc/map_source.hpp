// MapSource: a map as an author or an importer describes it, before compilation. Positions are
// source map metres (x east, y north) — map.toml gives them directly, the OSM importer projects
// latitude/longitude around the extract's centre. Cross-references are already indices; the
// parsers resolve ids and report unknown or duplicate ones with the file and line.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "map/map_format.hpp"

namespace kiosk::mapsrc {

struct Vec2d {
  double x = 0.0;  // map metres, east
  double y = 0.0;  // map metres, north
};

struct SourceNode {
  std::string id;
  Vec2d at;
};

struct SourceEdge {
  std::uint32_t a = map::kNone;  // node indices
  std::uint32_t b = map::kNone;
  map::PathKind kind = map::PathKind::footway;
};

struct SourceDestination {
  std::string id;
  std::string name_en;
  std::string name_ja;
  std::string category;
  std::vector<std::string> aliases;
  std::uint32_t node = map::kNone;  // where routes end
  std::optional<Vec2d> marker;      // default: centre of the outline, else the node
  std::vector<Vec2d> outline;       // the building, drawn on the poster (may be empty)
  // How far the place lies from the nearest walkable way it is routed on (set by the OSM
  // importer, which snaps places to the network; 0 where the source names the node itself).
  double off_network_m = 0.0;
};

// A building without a destination of its own (drawn, not routed to).
struct SourceBuilding {
  std::string label_en;
  std::string label_ja;
  std::vector<Vec2d> outline;
};

struct BoardGeometry {
  double width_m = 1.2;  // DESIGN.md §5 default board
  double height_m = 0.9;
  double lower_edge_m = 0.9;  // height of the lower edge above the floor
};

// How map coordinates fall on the board: the extent (default: everything in the map) rotated
// by rotation_deg counterclockwise, scaled uniformly and centred inside the board less margin_m.
struct Placement {
  std::optional<Vec2d> extent_min;
  std::optional<Vec2d> extent_max;
  double rotation_deg = 0.0;  // 0: north up
  double margin_m = 0.05;     // board metres kept free at each edge (registration marks)
};

struct MapSource {
  std::string name;  // the source file, prefixing errors
  std::string title_en;
  std::string title_ja;
  std::string attribution;
  BoardGeometry board;
  Placement placement;
  // Cost multiplier per map::PathKind (footway, steps, road, ramp).
  std::array<double, map::kPathKindCount> weights = {1.0, 1.5, 1.2, 1.0};
  double landmark_radius_m = 0.04;  // board metres: a turn names a destination this close
                                    // (to its outline, or its marker without one)
  std::vector<SourceNode> nodes;
  std::vector<SourceEdge> edges;
  std::vector<SourceDestination> destinations;
  std::vector<SourceBuilding> buildings;
  std::uint32_t here = map::kNone;  // "you are here" node
};

}  // namespace kiosk::mapsrc
