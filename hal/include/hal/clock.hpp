// hal::Clock: the loop's time. The monotonic backend reads CLOCK_MONOTONIC and sleeps with
// absolute deadlines (clock_nanosleep TIMER_ABSTIME); the simulated one (--fast, tests) jumps
// straight to the deadline, so a whole visit runs as fast as the CPU allows and the same
// scenario always gives the same ticks.
#pragma once

#include <cstdint>

namespace kiosk::hal {

class Clock {
 public:
  virtual ~Clock() = default;
  virtual std::int64_t now_ns() const = 0;
  // Returns at (or, on a real clock, just after) deadline_ns; at once when it has passed.
  virtual void sleep_until_ns(std::int64_t deadline_ns) = 0;
  virtual bool simulated() const = 0;
};

}  // namespace kiosk::hal
