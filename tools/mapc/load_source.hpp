// Picks the reader by file name: *.toml -> map.toml, *.osm / *.osm.bz2 / *.osm.gz / *.pbf ->
// OpenStreetMap. The board and placement options apply to OSM input (map.toml carries its own).
#pragma once

#include <string>

#include "core/result.hpp"
#include "mapc/map_source.hpp"
#include "mapc/osm_source.hpp"

namespace kiosk::mapsrc {

Result<MapSource> load_source(const std::string& path, const OsmOptions& osm = {});

}  // namespace kiosk::mapsrc
