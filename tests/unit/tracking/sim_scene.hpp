// Test scenes for the tracker: a scenario of people on paths, rendered by the sim depth camera
// mounted as on board/sim/board.toml, and a loop that feeds its frames to a tracker.
#pragma once

#include <functional>
#include <memory>

#include "hal/sim/scenario.hpp"
#include "hal/sim/sim_depth_source.hpp"
#include "tracking/sensor_pose.hpp"
#include "tracking/tracker.hpp"

namespace kiosk::tracking::test {

inline SensorPose board_sensor_pose() { return sensor_pose_from_mount({0.6f, 2.2f, 0.05f}, 35.0f, 0.0f); }

inline hal::sim::Person walker(std::vector<hal::sim::PathKey> path, float height_m = 1.72f) {
  hal::sim::Person p;
  p.name = "visitor";
  p.height_m = height_m;
  p.path = std::move(path);
  return p;
}

inline hal::sim::Scenario scene(std::vector<hal::sim::Person> people) {
  hal::sim::Scenario s;
  s.source_name = "test scene";
  s.name = "test";
  s.people = std::move(people);
  return s;
}

struct Frame {
  double t_s;
  const VisitorEstimate& estimate;
  const Tracker& tracker;
};

// Renders the scene at 30 fps from 0 to until_s and hands every estimate to `check`.
inline void run_scene(const hal::sim::Scenario& scenario, double until_s,
                      const std::function<void(const Frame&)>& check, const TrackerSettings& settings = {}) {
  const DepthIntrinsics intrinsics;
  auto source = hal::sim::SimDepthSource::create(scenario, intrinsics, board_sensor_pose());
  ASSERT_TRUE(source) << source.error().message;
  auto tracker = Tracker::create(settings, intrinsics, board_sensor_pose());
  ASSERT_TRUE(tracker) << tracker.error().message;
  DepthImage image;
  image.allocate(intrinsics);
  for (int k = 0; k / 30.0 <= until_s; ++k) {
    const auto now_ns = static_cast<std::int64_t>(k) * 1'000'000'000 / 30;
    ASSERT_TRUE((*source)->read_frame(now_ns, now_ns, image));
    const VisitorEstimate& e = tracker->update(image.view());
    check(Frame{k / 30.0, e, *tracker});
  }
}

}  // namespace kiosk::tracking::test
