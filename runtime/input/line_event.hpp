// An edge on one of the board's digital input lines (a button or the presence sensor), as a
// HAL backend reports it: raw, with contact chatter. Plain data shared by hal/ backends and
// the debouncer here.
#pragma once

#include <cstdint>

namespace kiosk::input {

struct LineEvent {
  std::int64_t timestamp_ns = 0;  // CLOCK_MONOTONIC (or the sim clock)
  std::uint16_t line = 0;         // index into the board's line list
  bool active = false;            // true: pressed / someone present (active level applied)
};

}  // namespace kiosk::input
