// The fixed-period loop: tick k starts at start + k * period on the given clock, reached by an
// absolute sleep, so lateness never accumulates. A tick that ends after the next period has
// begun is an overrun: the periods it ran into are skipped (and counted), and the loop goes on
// at the next period boundary still ahead, never bursting to catch up.
#pragma once

#include <cstdint>

#include "hal/clock.hpp"

namespace kiosk::firmware {

class TickLoop {
 public:
  TickLoop(hal::Clock& clock, std::int64_t period_ns) : clock_(&clock), period_ns_(period_ns) {}

  // The first tick starts now.
  void start() {
    next_ns_ = clock_->now_ns();
    started_ = true;
  }
  // Sleeps until the start of the next tick that is still ahead; returns its start time.
  std::int64_t wait_next();

  std::int64_t period_ns() const { return period_ns_; }
  std::uint64_t overruns() const { return overruns_; }        // ticks that ran into the next period
  std::uint64_t skipped_periods() const { return skipped_; }  // periods that had no tick because of them

 private:
  hal::Clock* clock_;
  std::int64_t period_ns_;
  std::int64_t next_ns_ = 0;
  bool started_ = false;
  std::uint64_t overruns_ = 0;
  std::uint64_t skipped_ = 0;
};

}  // namespace kiosk::firmware
