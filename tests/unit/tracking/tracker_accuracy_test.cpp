// The tracker on the sim depth camera: a scripted walk is tracked within 5 cm of the truth.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "sim_scene.hpp"

namespace kiosk::tracking {
namespace {

using hal::sim::PathKey;
using test::Frame;

std::vector<PathKey> the_walk() {
  return {{1.0, {1.8f, 2.4f}}, {3.0, {0.8f, 1.2f}}, {5.0, {0.8f, 1.2f}}, {7.0, {-0.4f, 1.6f}}, {8.5, {-0.4f, 1.6f}}};
}

TEST(TrackerAccuracy, WalkIsTrackedWithin5cmOfTheScenario) {
  const auto scenario = test::scene({test::walker(the_walk())});
  double max_error_m = 0, sum_error_m = 0, max_raw_m = 0;
  Eigen::Vector2d raw_bias = Eigen::Vector2d::Zero();
  int n = 0;
  test::run_scene(scenario, 8.4, [&](const Frame& f) {
    Eigen::Vector2f truth;
    if (!hal::sim::person_floor_at(scenario.people[0], f.t_s, &truth) || f.t_s < 1.6) return;
    ASSERT_TRUE(f.estimate.seen) << "t = " << f.t_s;
    const Eigen::Vector2f tracked(f.estimate.position_world_m.x(), f.estimate.position_world_m.z());
    const Eigen::Vector2f raw(f.estimate.raw_position_world_m.x(), f.estimate.raw_position_world_m.z());
    const double error_m = (tracked - truth).norm();
    max_error_m = std::max(max_error_m, error_m);
    max_raw_m = std::max(max_raw_m, static_cast<double>((raw - truth).norm()));
    raw_bias += (raw - truth).cast<double>();
    sum_error_m += error_m;
    ++n;
    EXPECT_LT(error_m, 0.05) << "t = " << f.t_s << " truth " << truth.transpose() << " tracked " << tracked.transpose();
  });
  std::printf("walk: %d frames, position error mean %.1f cm, max %.1f cm (raw max %.1f cm, raw bias %.1f, %.1f cm)\n",
              n, 100 * sum_error_m / n, 100 * max_error_m, 100 * max_raw_m, 100 * raw_bias.x() / n,
              100 * raw_bias.y() / n);
  EXPECT_GT(n, 150);
}

}  // namespace
}  // namespace kiosk::tracking
