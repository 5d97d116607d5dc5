// kinect2-probe's commands (main.cpp parses the arguments).
#pragma once

#include <optional>
#include <string>

#include "hal/kinect2/depth_decoder.hpp"
#include "tracking/depth_image.hpp"

namespace kiosk::tools::kinect2_probe {

struct Mount {
  float x_m = 0.6f, y_m = 2.2f, z_m = 0.05f;  // board/sim/board.toml's [depth] mount
  float pitch_down_deg = 35.0f, yaw_deg = 0.0f;
};

struct Options {
  std::string serial;
  std::string file;
  double seconds = 10.0;
  std::optional<std::string> json;  // --json [FILE]: "" is stdout
  bool flat_p0 = false;
  hal::kinect2::DecoderSettings decoder;
  Mount mount;
};

int list_sensors(const Options& o);
int info(const Options& o);
int record(const Options& o);
int replay(const Options& o);
int synth(const Options& o);

}  // namespace kiosk::tools::kinect2_probe
