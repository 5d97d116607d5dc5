// Shared by the Kinect v2 integration tests: the emulated sensor with a scene from the sim
// (two people in the sim board's room), the driver's settings for it, and frame reading.
#pragma once

#include <gtest/gtest.h>

#include <chrono>
#include <memory>

#include "../../unit/kinect2/kinect2_scenes.hpp"
#include "emulated_kinect.hpp"
#include "hal/kinect2/kinect2_depth_source.hpp"

namespace kiosk::hal::kinect2::test {

inline std::int64_t mono_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

// The scene of frame `sequence`, cached per sequence (rendering is the slow part).
inline emulator::EmulatedKinect::Scene people_scene(const DeviceTables& tables) {
  struct Cache {
    std::vector<std::uint16_t> depth;
  };
  auto cache = std::make_shared<Cache>();
  cache->depth = room_with_people(tables, 0.0);
  return [cache](std::uint32_t, double, std::vector<std::uint16_t>& depth) { depth = cache->depth; };
}

inline std::unique_ptr<emulator::EmulatedKinect> make_kinect(emulator::DeviceOptions options = {}) {
  auto scene = people_scene(options.tables);
  return std::make_unique<emulator::EmulatedKinect>(std::move(options), std::move(scene));
}

// Reads frames until `count` arrived or `timeout` passed; returns how many arrived.
inline int read_frames(Kinect2DepthSource& source, int count, std::chrono::milliseconds timeout,
                       tracking::DepthImage& image, std::string* last_error = nullptr) {
  int got = 0;
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (got < count && std::chrono::steady_clock::now() < until) {
    const std::int64_t now = mono_ns();
    auto r = source.read_frame(now, now + 200'000'000, image);
    if (!r) {
      if (last_error) *last_error = r.error().message;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      continue;
    }
    if (*r) ++got;
  }
  return got;
}

}  // namespace kiosk::hal::kinect2::test
