// A depth image as the tracker sees it: 16-bit millimetres per pixel (0 = no reading), the
// camera's pinhole intrinsics, and where the camera hangs in the world frame. Plain data, so
// that hal depth sources (Kinect v2, a V4L2 Z16 camera, the sim) fill it and runtime/tracking
// reads it without either knowing the other.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <span>
#include <vector>

namespace kiosk::tracking {

struct DepthIntrinsics {
  int width_px = 512;  // Kinect v2 depth: 512 x 424, fx = fy ~ 365 px
  int height_px = 424;
  float fx_px = 365.0f;
  float fy_px = 365.0f;
  float cx_px = 256.0f;
  float cy_px = 212.0f;
};

// Camera frame: x right, y down, z forward (optical axis), metres. camera_to_world maps it
// into the world frame (x along the wall, y up, z out of the wall into the room).
struct SensorPose {
  Eigen::Isometry3f camera_to_world = Eigen::Isometry3f::Identity();
};

// One frame; `depth_mm` has width_px * height_px values, row 0 at the top of the image.
struct DepthImageView {
  std::int64_t timestamp_ns = 0;
  std::uint64_t sequence = 0;
  DepthIntrinsics intrinsics;
  std::span<const std::uint16_t> depth_mm;
};

// An owning frame buffer, allocated once (before the loop) and refilled by a depth source.
struct DepthImage {
  std::int64_t timestamp_ns = 0;
  std::uint64_t sequence = 0;
  DepthIntrinsics intrinsics;
  std::vector<std::uint16_t> depth_mm;

  void allocate(const DepthIntrinsics& in) {
    intrinsics = in;
    depth_mm.assign(static_cast<std::size_t>(in.width_px) * static_cast<std::size_t>(in.height_px), 0);
  }
  DepthImageView view() const { return {timestamp_ns, sequence, intrinsics, depth_mm}; }
};

}  // namespace kiosk::tracking
