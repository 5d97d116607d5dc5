// A simulated clock for --fast runs and tests: time only moves when the loop sleeps (to the
// deadline at once) or when a test advances it, so runs are deterministic and as fast as the
// CPU allows. advance_ns() lets a test make a tick "take" time, to exercise overrun handling.
#pragma once

#include <algorithm>
#include <atomic>

#include "hal/clock.hpp"

namespace kiosk::hal {

class SimClock final : public Clock {
 public:
  explicit SimClock(std::int64_t start_ns = 0) : now_ns_(start_ns) {}
  std::int64_t now_ns() const override { return now_ns_.load(std::memory_order_acquire); }
  void sleep_until_ns(std::int64_t deadline_ns) override {
    now_ns_.store(std::max(now_ns(), deadline_ns), std::memory_order_release);
  }
  bool simulated() const override { return true; }
  void advance_ns(std::int64_t ns) { now_ns_.fetch_add(ns, std::memory_order_acq_rel); }

 private:
  std::atomic<std::int64_t> now_ns_;
};

}  // namespace kiosk::hal
