// What each destination of a map may be called aloud: its id ("main_gate" -> "main gate"), its
// English name and its speech aliases. Index i is map.destinations()[i].
#pragma once

#include <vector>

#include "map/map_view.hpp"
#include "speech/grammar.hpp"

namespace kiosk::speech {

std::vector<DestinationSpeech> destination_speech(const map::MapView& map);

}  // namespace kiosk::speech
