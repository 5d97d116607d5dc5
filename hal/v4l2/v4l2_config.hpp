// What hal/v4l2 opens: one depth camera node and the format, size and rate to stream, with the
// depth units and intrinsics the board gives (UVC does not carry them). Plain data; firmware
// fills it from board.toml (keys in README.md).
#pragma once

#include <linux/videodev2.h>

#include <cstdint>
#include <string>

#include "tracking/depth_image.hpp"

namespace kiosk::hal::v4l2 {

struct V4l2DepthConfig {
  std::string config_key = "depth";  // prefix of every error ("depth.device: ...")
  // A path ("/dev/video2", "/dev/v4l/by-id/usb-Intel...-video-index0") or a bare
  // /dev/v4l/by-id name, which stays the same across reboots and ports.
  std::string device;
  std::uint32_t pixel_format = V4L2_PIX_FMT_Z16;  // or Y16 (same layout: vivid, test devices)
  int fps = 30;
  int buffer_count = 4;                  // the ring of mmap buffers asked for (the driver may give more)
  float depth_units_mm = 1.0f;           // millimetres per count
  tracking::DepthIntrinsics intrinsics;  // its width_px x height_px is the size negotiated
  tracking::SensorPose pose;
  std::int64_t retry_interval_ns = 1'000'000'000;  // an unplugged camera is reopened this often
};

// "Z16 " from V4L2_PIX_FMT_Z16, and back ("" when not four printable characters).
std::string fourcc_name(std::uint32_t fourcc);
std::uint32_t fourcc_from(const std::string& name);

}  // namespace kiosk::hal::v4l2
