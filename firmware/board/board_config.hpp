// board.toml: what one board is made of and how it is installed. Which backend serves each
// HAL interface, the display, the input lines (names, debounce), where the depth sensor hangs,
// how tracking decides someone is there, how speech listens, and the guide's timings.
// Format: board/sim/board.toml (every key commented). Errors name the file, line and key.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/result.hpp"
#include "tracking/depth_image.hpp"

namespace kiosk::firmware {

struct InputLineConfig {
  std::string name;         // "up", "down", "select", "back", "talk", "presence", "dest:<id>"
  double debounce_ms = 20;
};

struct BoardConfig {
  std::string name;
  std::filesystem::path source;  // the file it came from (relative paths are resolved from it)

  std::string display_backend = "offscreen";
  int display_width_px = 960;
  int display_height_px = 540;
  bool show_poster = false;      // the sim's wall view: the printed map drawn under the projection

  double fps = 30;
  double budget_share = 0.8;

  std::string input_backend = "sim";
  std::vector<InputLineConfig> lines;

  std::string depth_backend = "sim";  // or "kinect2" (hal/kinect2: a Kinect v2 on USB 3)
  // "kinect2": the sensor's serial ("" = the only one), and the decoder's optional filters. The
  // intrinsics below are then the sensor's own (read from it); the keys serve the sim only.
  std::string depth_serial;
  bool depth_bilateral_filter = false;
  bool depth_edge_filter = false;
  tracking::DepthIntrinsics depth_intrinsics;
  tracking::SensorPose depth_pose;

  int min_blob_pixels = 400;
  double presence_on_s = 0.5;
  double presence_off_s = 1.5;
  // x_min, x_max, z_min, z_max (world metres): where a visitor stands to use the kiosk.
  double zone_x_min_m = -0.8, zone_x_max_m = 2.0, zone_z_min_m = 0.3, zone_z_max_m = 2.5;

  std::string audio_capture_backend = "sim";
  std::string audio_playback_backend = "sim";
  // ALSA PCM names when a backend is "alsa": "hw:CARD=Sensor" is the Kinect v2's microphone
  // array; capture_channels 0 takes as many as the device offers (mixed down to mono).
  std::string audio_capture_device = "default";
  int audio_capture_channels = 0;
  std::string audio_playback_device = "default";
  std::string listen_mode = "push-to-talk";  // or "presence"

  std::string variant = "full";
  double greet_s = 4.0;
  double select_timeout_s = 30.0;
  double confirm_timeout_s = 8.0;
  double farewell_s = 3.0;

  // The index of a line by name, or -1.
  int line_index(std::string_view line_name) const;
};

Result<BoardConfig> load_board_config(const std::filesystem::path& file);
Result<BoardConfig> parse_board_config(std::string_view toml_text, const std::string& source_name);

}  // namespace kiosk::firmware
