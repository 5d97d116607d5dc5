#include "firmware/loop/tick_loop.hpp"

#include <gtest/gtest.h>

#include "hal/clock/sim_clock.hpp"

namespace kiosk::firmware {
namespace {

constexpr std::int64_t kPeriod = 33'333'333;

TEST(TickLoop, TicksStartOnThePeriodGrid) {
  hal::SimClock clock(1000);
  TickLoop loop(clock, kPeriod);
  loop.start();
  for (int k = 1; k <= 5; ++k) {
    clock.advance_ns(5'000'000);  // 5 ms of work
    EXPECT_EQ(loop.wait_next(), 1000 + k * kPeriod);
  }
  EXPECT_EQ(loop.overruns(), 0u);
}

TEST(TickLoop, AnOverrunSkipsTheMissedPeriodsInsteadOfBursting) {
  hal::SimClock clock(0);
  TickLoop loop(clock, kPeriod);
  loop.start();
  clock.advance_ns(2 * kPeriod + 1'000'000);  // a tick that took just over two periods
  const std::int64_t next = loop.wait_next();
  EXPECT_EQ(next, 3 * kPeriod) << "the next boundary still ahead";
  EXPECT_EQ(loop.overruns(), 1u);
  EXPECT_EQ(loop.skipped_periods(), 2u);
  clock.advance_ns(1'000'000);
  EXPECT_EQ(loop.wait_next(), 4 * kPeriod) << "and on the grid again, one tick per period";
  EXPECT_EQ(loop.overruns(), 1u);
}

TEST(TickLoop, ATickEndingExactlyOnTheBoundaryIsNoOverrun) {
  hal::SimClock clock(0);
  TickLoop loop(clock, kPeriod);
  loop.start();
  clock.advance_ns(kPeriod);
  EXPECT_EQ(loop.wait_next(), kPeriod);
  EXPECT_EQ(loop.overruns(), 0u);
}

}  // namespace
}  // namespace kiosk::firmware
