#include "firmware/loop/tick_loop.hpp"

namespace kiosk::firmware {

std::int64_t TickLoop::wait_next() {
  if (!started_) start();
  else next_ns_ += period_ns_;
  const std::int64_t now = clock_->now_ns();
  if (now > next_ns_) {
    // The last tick ended inside a later period: skip every period that has begun.
    const std::int64_t late = now - next_ns_;
    const std::int64_t missed = late / period_ns_ + 1;
    ++overruns_;
    skipped_ += static_cast<std::uint64_t>(missed);
    next_ns_ += missed * period_ns_;
  }
  clock_->sleep_until_ns(next_ns_);
  return next_ns_;
}

}  // namespace kiosk::firmware
