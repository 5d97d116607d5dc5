#include "firmware/board/board_v4l2.hpp"

#include <cmath>

#include "hal/v4l2/v4l2_depth_source.hpp"

namespace kiosk::firmware {

Status open_v4l2_depth(Board& board) {
  const BoardConfig& c = board.config;
  hal::v4l2::V4l2DepthConfig v;
  v.device = c.depth_device;
  v.pixel_format = hal::v4l2::fourcc_from(c.depth_format);
  v.fps = c.depth_fps;
  v.buffer_count = c.depth_buffers;
  v.depth_units_mm = static_cast<float>(c.depth_units_mm);
  v.intrinsics = c.depth_intrinsics;
  v.pose = c.depth_pose;
  v.retry_interval_ns = static_cast<std::int64_t>(std::llround(c.depth_retry_s * 1e9));
  auto depth = hal::v4l2::V4l2DepthSource::open(std::move(v));
  if (!depth) return make_error(c.source.string() + ": " + depth.error().message);
  board.depth = std::move(*depth);
  return {};
}

}  // namespace kiosk::firmware
