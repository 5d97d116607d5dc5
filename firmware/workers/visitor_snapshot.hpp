// What the depth worker hands the tick about the visitor: plain values, copied through a
// lock-free queue (visitor_feed.hpp).
#pragma once

#include <Eigen/Core>
#include <cstdint>

namespace kiosk::firmware {

// Plain values only: it crosses threads through the SpscQueue.
struct VisitorSnapshot {
  bool valid = false;      // false until the first frame was tracked
  bool present = false;    // someone stands in the interaction zone (with hysteresis)
  int people_seen = 0;     // everyone in view
  float x_m = 0, z_m = 0;  // on the floor (world x along the wall, z out of it)
  std::int64_t timestamp_ns = 0;
  Eigen::Vector3f position_world() const { return {x_m, 0.0f, z_m}; }
};

}  // namespace kiosk::firmware
