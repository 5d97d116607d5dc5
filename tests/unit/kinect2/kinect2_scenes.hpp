// Known depth scenes for the Kinect v2 tests: the sim's bodies in a room (hal/sim, noise off)
// seen through the synthetic sensor's intrinsics, and helpers that compare decoded depth.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "hal/kinect2/command_codec.hpp"
#include "hal/kinect2/raw_frame_encoder.hpp"
#include "hal/sim/scenario.hpp"
#include "hal/sim/sim_depth_source.hpp"
#include "tracking/sensor_pose.hpp"

namespace kiosk::hal::kinect2::test {

inline tracking::DepthIntrinsics intrinsics_of(const DeviceTables& t) {
  return {kWidth, kHeight, t.params.fx, t.params.fy, t.params.cx, t.params.cy};
}

// Two visitors in front of the board, in the room of the sim board, at time t_s.
inline std::vector<std::uint16_t> room_with_people(const DeviceTables& tables, double t_s = 0.0) {
  sim::Scenario s;
  s.source_name = "kinect2 test scene";
  s.name = "two people";
  sim::Person a;
  a.name = "near";
  a.height_m = 1.75f;
  a.path = {{0.0, {0.5f, 1.2f}}, {10.0, {1.0f, 1.0f}}};
  sim::Person b;
  b.name = "far";
  b.height_m = 1.6f;
  b.path = {{0.0, {-0.3f, 2.6f}}, {10.0, {0.2f, 2.4f}}};
  s.people = {a, b};
  s.room.side_walls = true;
  s.room.back_wall_z_m = 4.0f;
  sim::SimDepthSettings settings;
  settings.noise = false;
  auto source = sim::SimDepthSource::create(
      s, intrinsics_of(tables), tracking::sensor_pose_from_mount({0.6f, 2.2f, 0.05f}, 35.0f, 0.0f), settings);
  EXPECT_TRUE(source) << (source ? "" : source.error().message);
  std::vector<std::uint16_t> depth(kPixels, 0);
  if (source) (*source)->render(t_s, 0, depth);
  return depth;
}

struct Comparison {
  double median_error_mm = 1e9;
  double p95_error_mm = 1e9;
  double valid_share = 0;  // of the scene's pixels in range (and not on the dead columns)
  std::size_t in_range = 0;
};

inline Comparison compare(const std::vector<std::uint16_t>& truth, const std::vector<std::uint16_t>& decoded,
                          float min_mm = 500, float max_mm = 4500) {
  std::vector<double> errors;
  Comparison c;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const std::size_t x = i % kWidth;
    if (truth[i] < min_mm || truth[i] > max_mm || x == 0 || x == kWidth - 1) continue;
    ++c.in_range;
    if (decoded[i] == 0) continue;
    errors.push_back(std::fabs(static_cast<double>(decoded[i]) - truth[i]));
  }
  if (errors.empty() || c.in_range == 0) return c;
  std::sort(errors.begin(), errors.end());
  c.median_error_mm = errors[errors.size() / 2];
  c.p95_error_mm = errors[errors.size() * 95 / 100];
  c.valid_share = static_cast<double>(errors.size()) / static_cast<double>(c.in_range);
  return c;
}

}  // namespace kiosk::hal::kinect2::test
