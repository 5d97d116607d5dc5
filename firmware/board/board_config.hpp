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

// Where a line is on a GPIO chip (input.backend / output.backend = "gpio"): its offset or its
// name on the chip, active-low, and (inputs) the pull resistor.
struct GpioWiring {
  int offset = -1;        // -1: by chip_line
  std::string chip_line;  // the line's name on the chip ("BTN_SELECT")
  bool active_low = false;
  std::string bias = "as-is";  // "as-is", "disable", "pull-up", "pull-down"
};

struct InputLineConfig {
  std::string name;  // "up", "down", "select", "back", "talk", "presence", "dest:<id>"
  double debounce_ms = 20;
  GpioWiring gpio;
};

// A lamp: "listening" (lit while the recogniser listens) or "backlight:<input line>" (lit
// while that button does something).
struct OutputLineConfig {
  std::string name;
  GpioWiring gpio;
};

// [update]: content updates (firmware/update). Relative paths are from the board.toml's folder;
// guide-appliance's --update-* flags override each key.
struct BoardUpdateConfig {
  std::filesystem::path data_dir;           // the slots: <data_dir>/content/{a,b} and the state; empty: updates off
  std::filesystem::path inbox;              // a folder bundles are dropped into; empty: none
  bool usb = false;                         // bundles at the root of newly mounted filesystems
  std::string url;                          // a fleet channel (http:// or https://); empty: none
  std::filesystem::path ca;                 // a pinned CA (PEM) for the channel; empty: the system's CAs
  double interval_s = 15 * 60;              // how often the channel is asked
  std::vector<std::filesystem::path> keys;  // trusted public keys (several: rotation)
  bool allow_rollback = false;              // accept a lower version signed as a rollback bundle
};

// [calibration]: on-site projector calibration (firmware/calibration/).
struct BoardCalibrationConfig {
  // Held together at boot, they start a calibration session; empty: never at boot (the
  // appliance's --calibrate still does). Two to four of the board's input lines.
  std::vector<std::string> enter_buttons;
  // The saved calibration; default <update.data_dir>/calibration.toml, else
  // /var/lib/guide-kiosk/calibration.toml (outside the content slots: an update keeps it).
  std::filesystem::path file;
  bool file_named = false;  // board.toml named it (else --update-data's folder moves it there too)
};

struct BoardConfig {
  std::string name;
  std::filesystem::path source;  // the file it came from (relative paths are resolved from it)

  std::string display_backend = "offscreen";
  int display_width_px = 960;
  int display_height_px = 540;
  bool show_poster = false;  // the sim's wall view: the printed map drawn under the projection
  // The guide's body where it stands in front of the printed map (render::BodyOverBoardStyle):
  // "solid" (as it is), "light" (blended over the map) or "outline" (its silhouette, the map
  // showing through); the pointing arm from the elbow out stays solid.
  std::string body_over_board = "solid";
  bool route_over_body = false;  // the route and markers drawn again over the body where they overlap
  // backend "kms": the projector through DRM/KMS (hal/display_kms). The mode gives the size:
  // width_px/height_px are not read and are set to the opened mode's (rotated) size.
  std::string display_device;              // "/dev/dri/card0"; empty: the first card with a connected connector
  std::string display_connector;           // "HDMI-A-1"; empty: the first connected one
  std::string display_mode = "preferred";  // "1920x1080@60", "1920x1080" or "preferred"
  int display_rotation_deg = 0;            // 0, 90, 180, 270 (clockwise on the wall)
  bool display_mirror = false;             // rear projection: flipped left-right after the rotation
  std::string display_api = "auto";        // "auto", "atomic", "legacy" (forces the legacy API)

  double fps = 30;
  double budget_share = 0.8;

  std::string input_backend = "sim";  // or "gpio"
  std::vector<InputLineConfig> lines;
  std::string input_chip;     // gpio: a path, a /dev name or the chip's label
  double gpio_retry_s = 1.0;  // gpio: a lost chip is reopened this often

  std::string output_backend = "none";  // "sim" (recorded), "gpio" or "none"
  std::vector<OutputLineConfig> outputs;
  std::string output_chip;  // gpio

  std::string depth_backend = "sim";  // or "v4l2", or "kinect2" (hal/kinect2: a Kinect v2 on USB 3)
  // "kinect2": the sensor's serial ("" = the only one), and the decoder's optional filters. The
  // intrinsics below are then the sensor's own (read from it); the keys serve the sim only.
  std::string depth_serial;
  bool depth_bilateral_filter = false;
  bool depth_edge_filter = false;
  tracking::DepthIntrinsics depth_intrinsics;
  tracking::SensorPose depth_pose;
  // v4l2: the node (a path or a /dev/v4l/by-id name), its 16-bit format, rate, ring of
  // buffers and mm per count.
  std::string depth_device;
  std::string depth_format = "Z16";
  int depth_fps = 30;
  int depth_buffers = 4;
  double depth_units_mm = 1.0;
  double depth_retry_s = 1.0;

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
  // [guide] character: a character.blob, "mannequin", or empty: CONTENT/character.blob when there
  // (the project's default character), else the mannequin (firmware/guide/character_choice.hpp).
  std::string character;
  double greet_s = 4.0;
  double select_timeout_s = 30.0;
  double confirm_timeout_s = 8.0;
  double farewell_s = 3.0;
  BoardUpdateConfig update;
  BoardCalibrationConfig calibration;

  // The index of a line by name, or -1.
  int line_index(std::string_view line_name) const;
};

Result<BoardConfig> load_board_config(const std::filesystem::path& file);
Result<BoardConfig> parse_board_config(std::string_view toml_text, const std::string& source_name);

}  // namespace kiosk::firmware
