// Sentences for a leg, in English and Japanese, from fixed templates:
//   "Go straight for about 120 m past Main Library, then turn left."
//   「まっすぐ約120メートル進み、中央図書館のところで左に曲がります。」
// Distances are ground metres rounded to a step a person would say (10 m, 50 m above 300 m).
#pragma once

#include <string>

#include "map/legs.hpp"
#include "map/map_view.hpp"

namespace kiosk::map {

// Overwrites en and ja (their capacity is reused). `first` marks the first leg of a
// route from "you are here" ("From here, go straight ...").
void write_leg_text(const MapView& map, const Leg& leg, bool first, std::string& en, std::string& ja);

// The rounded distance a person would say, in ground metres; 0 when the map has no scale.
int spoken_distance_m(float ground_m);

}  // namespace kiosk::map
