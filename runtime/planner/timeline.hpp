// What the player plays, one entry per tick (the data is at the loop's 30 fps): a frame of the
// motion database and what it is for.
#pragma once

#include <cstdint>

namespace kiosk::planner {

enum class Phase : std::uint8_t {
  kIdle,      // no route: the guide stands and waits
  kApproach,  // on the way to the start of leg `leg` (between legs the guide looks at the visitor)
  kTrace,     // tracing leg `leg` with the fingertip
};

struct TimelineEntry {
  std::uint32_t frame = 0;
  std::int16_t leg = -1;
  Phase phase = Phase::kIdle;
  float progress = 0;  // 0..1 through the phase (time-based)
};

}  // namespace kiosk::planner
