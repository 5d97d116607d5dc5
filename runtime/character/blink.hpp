// When the character blinks: a closing of 0.07 s, a shut of 0.03 s and an opening of 0.1 s,
// every 2.5-5.5 s (people blink about every 4 s at rest), from a fixed pseudo-random sequence of
// intervals so that a run is reproducible. A pure function of time: no state, no allocation.
#pragma once

#include <cmath>
#include <cstdint>

namespace kiosk::character {

// 0 open .. 1 shut at `t_s` seconds since an arbitrary start.
inline float blink_weight(double t_s) {
  if (!(t_s >= 0)) return 0.0f;
  // Intervals repeat every 16 blinks; each drawn from a small LCG so no table is needed.
  double start = 0;
  std::uint32_t seed = 0x2545f491u;
  for (int k = 0;; ++k) {
    seed = seed * 1664525u + 1013904223u;
    const double interval = 2.5 + 3.0 * static_cast<double>(seed >> 8) / static_cast<double>(1u << 24);
    if (k == 16) {  // one whole cycle: skip ahead
      t_s = std::fmod(t_s, start);
      start = 0;
      k = -1;
      seed = 0x2545f491u;
      continue;
    }
    if (t_s < start + interval) {
      const double in = t_s - start - (interval - 0.2);
      if (in < 0) return 0.0f;
      if (in < 0.07) return static_cast<float>(in / 0.07);
      if (in < 0.10) return 1.0f;
      return static_cast<float>(1.0 - (in - 0.10) / 0.10);
    }
    start += interval;
  }
}

}  // namespace kiosk::character
