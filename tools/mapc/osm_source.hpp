// Importing an OpenStreetMap extract (.osm, .osm.bz2, .osm.pbf) with libosmium into a
// MapSource: walkable ways become the path network (clipped to the extract's <bounds>, kept
// to the largest connected part), named buildings and amenities (also shops, tourism, leisure,
// offices, stations) become destinations snapped to the nearest walkable node (with their distance
// from the nearest walkable way, which mapc checks: off_network.hpp), and "you are
// here" is the walkable node nearest the centre unless --here gives a position. The ODbL
// attribution travels into the blob and onto the poster.
#pragma once

#include <optional>
#include <string>

#include "core/result.hpp"
#include "mapc/map_source.hpp"

namespace kiosk::mapsrc {

struct OsmOptions {
  BoardGeometry board;
  Placement placement;  // extent options are ignored: the extent is what the import keeps
  double steps_weight = 1.5;
  double road_weight = 1.2;  // service/residential/... roads: a little less pleasant to walk
  struct LatLon {
    double lat = 0.0, lon = 0.0;
  };
  std::optional<LatLon> here;  // default: the walkable node nearest the centre
};

inline constexpr const char* kOsmAttribution = "Map data © OpenStreetMap contributors (ODbL)";

Result<MapSource> read_osm(const std::string& path, const OsmOptions& options = {});

}  // namespace kiosk::mapsrc
