// Finding a destination by what a visitor or an operator calls it: its id, its English or
// Japanese name, or one of its speech aliases. Matching ignores ASCII case, surrounding
// spaces and runs of inner spaces/underscores/hyphens ("main  library" = "Main-Library");
// Japanese text is compared as is (after trimming, including U+3000 ideographic spaces).
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

#include "map/map_view.hpp"

namespace kiosk::map {

// Index into map.destinations(): an exact id first, then names, then aliases.
std::optional<std::uint32_t> find_destination(const MapView& map, std::string_view query);

// True when a and b are equal under the normalisation above. No allocation.
bool names_match(std::string_view a, std::string_view b);

}  // namespace kiosk::map
