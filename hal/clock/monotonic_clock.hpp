// The box's clock: CLOCK_MONOTONIC, and absolute sleeps (clock_nanosleep with TIMER_ABSTIME,
// retried on EINTR), so that a late wake-up never shifts the next deadline.
#pragma once

#include "hal/clock.hpp"

namespace kiosk::hal {

class MonotonicClock final : public Clock {
 public:
  std::int64_t now_ns() const override;
  void sleep_until_ns(std::int64_t deadline_ns) override;
  bool simulated() const override { return false; }
};

}  // namespace kiosk::hal
