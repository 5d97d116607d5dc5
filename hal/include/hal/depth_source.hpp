// hal::DepthSource: depth frames with timestamps and intrinsics (Kinect v2 over libusb, a V4L2
// Z16 camera, or the sim's synthetic body renderer). Read from a worker thread (firmware's
// tracking worker), or inline in --fast runs, never in a way that blocks the tick.
#pragma once

#include <cstdint>
#include <string>

#include "core/result.hpp"
#include "tracking/depth_image.hpp"

namespace kiosk::hal {

class DepthSource {
 public:
  virtual ~DepthSource() = default;
  virtual tracking::DepthIntrinsics intrinsics() const = 0;
  // Where the sensor hangs (from the board config).
  virtual tracking::SensorPose pose() const = 0;
  // Fills `out` (allocated with intrinsics()) with the next frame. A real sensor waits for it
  // (at most until deadline_ns, then returns false); the sim renders the scene at now_ns.
  // Returns true when a frame was written.
  virtual Result<bool> read_frame(std::int64_t now_ns, std::int64_t deadline_ns, tracking::DepthImage& out) = 0;
  // Whether the sensor is there now (a backend that can lose it says so; the others always
  // are). Cheap, allocation-free, callable from any thread (the tick reads it).
  virtual bool connected() const { return true; }
  // While not connected: why, in words (for the report); may allocate, read on changes only.
  virtual std::string problem() const { return {}; }
};

}  // namespace kiosk::hal
