#include "firmware/board/board_kinect2.hpp"

#include "hal/kinect2/kinect2_depth_source.hpp"

namespace kiosk::firmware {

Status open_kinect2_depth(Board& board) {
  const BoardConfig& c = board.config;
  hal::kinect2::Kinect2Settings settings;
  settings.serial = c.depth_serial;
  settings.decoder.bilateral_filter = c.depth_bilateral_filter;
  settings.decoder.edge_filter = c.depth_edge_filter;
  settings.pose = c.depth_pose;
  auto source = hal::kinect2::Kinect2DepthSource::open(settings);
  if (!source) {
    const std::string key = c.depth_serial.empty() ? "depth.backend" : "depth.serial";
    return make_error(c.source.string() + ": " + key + ": " + source.error().message);
  }
  board.depth = std::move(*source);
  return {};
}

}  // namespace kiosk::firmware
