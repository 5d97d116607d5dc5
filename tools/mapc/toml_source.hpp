// Reading the project's own map source, map.toml (schema: data/maps/README.md). Every problem
// is an error "<file>:<line>: <what>"; toml++ exceptions stop here.
#pragma once

#include <string>
#include <string_view>

#include "core/result.hpp"
#include "mapc/map_source.hpp"

namespace kiosk::mapsrc {

Result<MapSource> read_map_toml(const std::string& path);
// `name` stands for the file in errors.
Result<MapSource> parse_map_toml(std::string_view text, const std::string& name);

}  // namespace kiosk::mapsrc
