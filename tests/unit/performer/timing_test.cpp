// Timing primitives: minimum jerk, Fitts, channels, the portable random source.
#include <gtest/gtest.h>

#include "performer/timing.hpp"

namespace kiosk::performer {
namespace {

TEST(MinimumJerk, StartsAndEndsAtRestWithPeakSpeedAtMidpoint) {
  EXPECT_DOUBLE_EQ(minimum_jerk(0), 0);
  EXPECT_DOUBLE_EQ(minimum_jerk(1), 1);
  EXPECT_DOUBLE_EQ(minimum_jerk(0.5), 0.5);
  const double h = 1e-5;
  EXPECT_NEAR((minimum_jerk(0.5 + h) - minimum_jerk(0.5 - h)) / (2 * h), 1.875, 1e-6);
  EXPECT_NEAR((minimum_jerk(h) - minimum_jerk(0)) / h, 0, 1e-6);
}

TEST(ReachProfile, DeceleratesLongerThanItAccelerates) {
  double best = 0, at = 0;
  for (double t = 0.01; t < 1; t += 0.01) {
    const double v = reach_profile(t + 0.005) - reach_profile(t - 0.005);
    if (v > best) best = v, at = t;
  }
  EXPECT_LT(at, 0.5);
}

TEST(Fitts, DurationGrowsWithDistanceWithinHumanRange) {
  EXPECT_LT(fitts_duration_s(0.2, 0.03), fitts_duration_s(0.6, 0.03));
  EXPECT_GT(fitts_duration_s(0.2, 0.03), 0.45);
  EXPECT_LT(fitts_duration_s(0.6, 0.03), 1.05);
}

TEST(Channel, MovesBetweenKeysAndHoldsOutside) {
  Channel<double> c(0.0);
  c.move(1, 2, 10);
  c.set(3, 5);
  EXPECT_DOUBLE_EQ(c.at(0), 0);
  EXPECT_DOUBLE_EQ(c.at(1.5), 5);
  EXPECT_DOUBLE_EQ(c.at(2.5), 10);
  EXPECT_DOUBLE_EQ(c.at(3.5), 5);
}

TEST(Rng, IsDeterministicAndItsNormalsHaveUnitSpread) {
  Rng a(7), b(7);
  double sum = 0, sq = 0;
  for (int i = 0; i < 20000; ++i) {
    const double x = a.normal();
    EXPECT_EQ(x, b.normal());
    sum += x;
    sq += x * x;
  }
  EXPECT_NEAR(sum / 20000, 0, 0.03);
  EXPECT_NEAR(sq / 20000, 1, 0.05);
}

}  // namespace
}  // namespace kiosk::performer
