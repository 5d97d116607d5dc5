#include "firmware/board/board_config.hpp"
#include "firmware/service/system_paths.hpp"

#include <cmath>

#include "config/toml_reader.hpp"
#include "core/file_io.hpp"
#include "hal/display_kms/kms_display.hpp"
#include "tracking/sensor_pose.hpp"

namespace kiosk::firmware {
namespace {

using config::Range;
using config::TomlReader;

// [display] with backend "kms": the mode, not width_px/height_px, gives the size.
void read_kms_display(TomlReader& r, const toml::table& root, BoardConfig& c) {
  c.display_device = r.string("display.device", c.display_device);
  c.display_connector = r.string("display.connector", c.display_connector);
  c.display_mode = r.string("display.mode", c.display_mode);
  hal::KmsDisplayOptions mode;
  if (Status s = hal::kms_mode_from_text(c.display_mode, mode); !s)
    r.fail(root.at_path("display.mode").node(), "display.mode", s.error().message);
  c.display_rotation_deg = static_cast<int>(r.number("display.rotation", c.display_rotation_deg, {0, 270}));
  if (auto rotation = hal::kms_rotation_from_degrees(c.display_rotation_deg); !rotation)
    r.fail(root.at_path("display.rotation").node(), "display.rotation", rotation.error().message);
  c.display_mirror = r.boolean("display.mirror", c.display_mirror);
  c.display_api = r.string("display.api", c.display_api, {"auto", "atomic", "legacy"});
}

void read_display(TomlReader& r, const toml::table& root, BoardConfig& c) {
  c.display_backend = r.string("display.backend", c.display_backend, {"offscreen", "kms"});
  if (c.display_backend == "kms") {
    read_kms_display(r, root, c);
  } else {
    c.display_width_px = static_cast<int>(r.number("display.width_px", c.display_width_px, {16, 7680}));
    c.display_height_px = static_cast<int>(r.number("display.height_px", c.display_height_px, {16, 4320}));
  }
  c.show_poster = r.boolean("display.show_poster", c.show_poster);
  c.body_over_board = r.string("display.body_over_board", c.body_over_board, {"solid", "light", "outline"});
  c.route_over_body = r.boolean("display.route_over_body", c.route_over_body);
  c.fps = r.number("loop.fps", c.fps, {1, 240});
  c.budget_share = r.number("loop.budget_share", c.budget_share, {0.1, 1.0});
}

// A line's place on its GPIO chip; with a gpio backend exactly one of offset / chip_line.
GpioWiring read_wiring(TomlReader& line, const toml::table* where, bool gpio, bool input) {
  GpioWiring w;
  w.offset = static_cast<int>(line.number("offset", -1, {-1, 4095}));
  w.chip_line = line.string("chip_line", "");
  w.active_low = line.boolean("active_low", false);
  if (input) w.bias = line.string("bias", w.bias, {"as-is", "disable", "pull-up", "pull-down"});
  if (line.ok() && gpio && (w.offset >= 0) == !w.chip_line.empty())
    line.fail(where, "offset", "give exactly one of offset and chip_line (the line's name on the chip)");
  return w;
}

Status read_lines(TomlReader& r, BoardConfig& c) {
  c.input_backend = r.string("input.backend", c.input_backend, {"sim", "gpio"});
  c.input_chip = r.string("input.chip", "");
  c.gpio_retry_s = r.number("input.retry_s", c.gpio_retry_s, {0.01, 600});
  if (r.ok() && c.input_backend == "gpio" && c.input_chip.empty())
    r.fail(nullptr, "input.chip", "missing (backend \"gpio\" needs the chip: a path, a /dev name or its label)");
  double debounce_ms = r.number("input.debounce_ms", 20, {0, 2000});
  auto tables = r.tables("input.line");
  for (std::size_t i = 0; i < tables.size(); ++i) {
    TomlReader line = r.nested(*tables[i], "input.line[" + std::to_string(i) + "]");
    InputLineConfig l{line.string("name", ""), line.number("debounce_ms", debounce_ms, {0, 2000}), {}};
    l.gpio = read_wiring(line, tables[i], c.input_backend == "gpio", true);
    if (line.ok() && l.name.empty()) line.fail(tables[i], "name", "missing (every line needs a name)");
    if (line.ok() && c.line_index(l.name) >= 0) line.fail(tables[i], "name", "\"" + l.name + "\" is named twice");
    if (!line.ok()) return line.error();
    c.lines.push_back(l);
  }
  return {};
}

Status read_outputs(TomlReader& r, BoardConfig& c) {
  c.output_backend = r.string("output.backend", c.output_backend, {"sim", "gpio", "none"});
  c.output_chip = r.string("output.chip", c.input_chip);
  if (r.ok() && c.output_backend == "gpio" && c.output_chip.empty())
    r.fail(nullptr, "output.chip", "missing (backend \"gpio\" needs the chip)");
  auto tables = r.tables("output.line");
  for (std::size_t i = 0; i < tables.size(); ++i) {
    TomlReader line = r.nested(*tables[i], "output.line[" + std::to_string(i) + "]");
    OutputLineConfig o{line.string("name", ""), read_wiring(line, tables[i], c.output_backend == "gpio", false)};
    const bool backlight = o.name.rfind("backlight:", 0) == 0;
    if (line.ok() && o.name != "listening" && !backlight)
      line.fail(tables[i], "name", "\"" + o.name + "\" is neither \"listening\" nor \"backlight:<input line>\"");
    if (line.ok() && backlight && c.line_index(o.name.substr(10)) < 0)
      line.fail(tables[i], "name", "\"" + o.name + "\": the board has no input line \"" + o.name.substr(10) + "\"");
    for (const OutputLineConfig& other : c.outputs)
      if (line.ok() && other.name == o.name) line.fail(tables[i], "name", "\"" + o.name + "\" is named twice");
    if (!line.ok()) return line.error();
    c.outputs.push_back(o);
  }
  return {};
}

void read_depth(TomlReader& r, BoardConfig& c) {
  c.depth_backend = r.string("depth.backend", c.depth_backend, {"sim", "v4l2", "kinect2"});
  c.depth_device = r.string("depth.device", "");
  if (r.ok() && c.depth_backend == "v4l2" && c.depth_device.empty())
    r.fail(nullptr, "depth.device", "missing (backend \"v4l2\" needs the node: a path or a /dev/v4l/by-id name)");
  c.depth_format = r.string("depth.format", c.depth_format, {"Z16", "Y16"});
  c.depth_fps = static_cast<int>(r.number("depth.fps", c.depth_fps, {1, 300}));
  c.depth_buffers = static_cast<int>(r.number("depth.buffers", c.depth_buffers, {2, 32}));
  c.depth_units_mm = r.number("depth.depth_units_mm", c.depth_units_mm, {0.001, 1000});
  c.depth_retry_s = r.number("depth.retry_s", c.depth_retry_s, {0.01, 600});
  c.depth_serial = r.string("depth.serial", c.depth_serial);
  c.depth_bilateral_filter = r.boolean("depth.bilateral_filter", c.depth_bilateral_filter);
  c.depth_edge_filter = r.boolean("depth.edge_filter", c.depth_edge_filter);
  tracking::DepthIntrinsics& in = c.depth_intrinsics;
  in.width_px = static_cast<int>(r.number("depth.width_px", in.width_px, {16, 4096}));
  in.height_px = static_cast<int>(r.number("depth.height_px", in.height_px, {16, 4096}));
  in.fx_px = static_cast<float>(r.number("depth.fx_px", in.fx_px, {1, 1e5}));
  in.fy_px = static_cast<float>(r.number("depth.fy_px", in.fy_px, {1, 1e5}));
  in.cx_px = static_cast<float>(r.number("depth.cx_px", in.width_px / 2.0, {0, 4096}));
  in.cy_px = static_cast<float>(r.number("depth.cy_px", in.height_px / 2.0, {0, 4096}));
  std::vector<double> position = r.numbers("depth.position_m", {0.6, 2.2, 0.05}, 3);
  double pitch = r.number("depth.pitch_down_deg", 35, {-90, 90});
  double yaw = r.number("depth.yaw_deg", 0, {-180, 180});
  c.depth_pose = tracking::sensor_pose_from_mount(Eigen::Vector3d(position[0], position[1], position[2]).cast<float>(),
                                                  static_cast<float>(pitch), static_cast<float>(yaw));
}

void read_tracking(TomlReader& r, BoardConfig& c) {
  c.min_blob_pixels = static_cast<int>(r.number("tracking.min_blob_pixels", c.min_blob_pixels, {1, 1e6}));
  c.presence_on_s = r.number("tracking.presence_on_s", c.presence_on_s, {0, 60});
  c.presence_off_s = r.number("tracking.presence_off_s", c.presence_off_s, {0, 60});
  std::vector<double> zone =
      r.numbers("tracking.interaction_zone_m", {c.zone_x_min_m, c.zone_x_max_m, c.zone_z_min_m, c.zone_z_max_m}, 4);
  c.zone_x_min_m = zone[0], c.zone_x_max_m = zone[1], c.zone_z_min_m = zone[2], c.zone_z_max_m = zone[3];
  if (r.ok() && (zone[0] >= zone[1] || zone[2] >= zone[3]))
    r.fail(nullptr, "tracking.interaction_zone_m", "must be [x_min, x_max, z_min, z_max] with min < max");
}

void read_audio_and_guide(TomlReader& r, BoardConfig& c) {
  c.audio_capture_backend = r.string("audio.capture_backend", c.audio_capture_backend, {"sim", "alsa", "none"});
  c.audio_playback_backend = r.string("audio.playback_backend", c.audio_playback_backend, {"sim", "alsa", "none"});
  c.audio_capture_device = r.string("audio.capture_device", c.audio_capture_device);
  c.audio_capture_channels = static_cast<int>(r.number("audio.capture_channels", c.audio_capture_channels, {0, 8}));
  c.audio_playback_device = r.string("audio.playback_device", c.audio_playback_device);
  c.listen_mode = r.string("audio.listen_mode", c.listen_mode, {"push-to-talk", "presence", "off"});
  c.variant = r.string("guide.variant", c.variant, {"full", "no-correction", "ik-only"});
  c.character = r.string("guide.character", c.character);
  c.greet_s = r.number("guide.greet_s", c.greet_s, {0, 60});
  c.select_timeout_s = r.number("guide.select_timeout_s", c.select_timeout_s, {1, 600});
  c.confirm_timeout_s = r.number("guide.confirm_timeout_s", c.confirm_timeout_s, {1, 600});
  c.farewell_s = r.number("guide.farewell_s", c.farewell_s, {0, 60});
}

std::filesystem::path board_relative(const std::string& source, const std::string& path) {
  if (path.empty() || std::filesystem::path(path).is_absolute()) return path;
  return (std::filesystem::path(source).parent_path() / path).lexically_normal();
}

void read_update(TomlReader& r, BoardConfig& c) {
  BoardUpdateConfig& u = c.update;
  const std::string& src = c.source.string();
  u.data_dir = board_relative(src, r.string("update.data_dir", ""));
  u.inbox = board_relative(src, r.string("update.inbox", ""));
  u.usb = r.boolean("update.usb", u.usb);
  u.url = r.string("update.url", "");
  if (r.ok() && !u.url.empty() && u.url.rfind("http://", 0) != 0 && u.url.rfind("https://", 0) != 0)
    r.fail(nullptr, "update.url", "must start with http:// or https://");
  u.ca = board_relative(src, r.string("update.ca", ""));
  u.interval_s = r.number("update.interval_s", u.interval_s, {1, 7 * 24 * 3600});
  for (const std::string& k : r.strings("update.keys")) u.keys.push_back(board_relative(src, k));
  u.allow_rollback = r.boolean("update.allow_rollback", u.allow_rollback);
  const bool sources = !u.inbox.empty() || u.usb || !u.url.empty();
  if (sources && u.data_dir.empty()) u.data_dir = kSystemUpdateDataDir;  // the documented system path
}

void read_calibration(TomlReader& r, const toml::table& root, BoardConfig& c) {
  BoardCalibrationConfig& k = c.calibration;
  const toml::node* at = root.at_path("calibration.enter_buttons").node();
  k.enter_buttons = r.strings("calibration.enter_buttons");
  const std::string file = r.string("calibration.file", "");
  k.file_named = !file.empty();
  k.file = file.empty()
               ? (c.update.data_dir.empty() ? std::filesystem::path(kSystemUpdateDataDir) : c.update.data_dir) /
                     kCalibrationFileName
               : board_relative(c.source.string(), file);
  if (!r.ok() || k.enter_buttons.empty()) return;
  if (k.enter_buttons.size() < 2 || k.enter_buttons.size() > 4)
    return r.fail(at, "calibration.enter_buttons", "must name two to four input lines (held together at boot)");
  for (std::size_t i = 0; i < k.enter_buttons.size(); ++i) {
    const std::string& b = k.enter_buttons[i];
    if (c.line_index(b) < 0)
      return r.fail(at, "calibration.enter_buttons", "\"" + b + "\": the board has no such input line");
    for (std::size_t j = 0; j < i; ++j)
      if (k.enter_buttons[j] == b) return r.fail(at, "calibration.enter_buttons", "\"" + b + "\" is named twice");
  }
  for (const char* role : {"up", "down", "select", "back"})
    if (c.line_index(role) < 0)
      return r.fail(
          at, "calibration.enter_buttons",
          std::string("calibration needs the input lines up, down, select and back; \"") + role + "\" is missing");
}

}  // namespace

int BoardConfig::line_index(std::string_view line_name) const {
  for (std::size_t i = 0; i < lines.size(); ++i)
    if (lines[i].name == line_name) return static_cast<int>(i);
  return -1;
}

Result<BoardConfig> parse_board_config(std::string_view toml_text, const std::string& source_name) {
  auto root = config::parse_toml(toml_text, source_name);
  if (!root) return root.error();
  TomlReader r(*root, source_name);
  BoardConfig c;
  c.source = source_name;
  c.name = r.string("board.name", "");
  if (r.ok() && c.name.empty()) r.fail(&*root, "board.name", "missing (every board has a name)");
  read_display(r, *root, c);
  if (Status s = read_lines(r, c); !s) return s.error();
  if (Status s = read_outputs(r, c); !s) return s.error();
  read_depth(r, c);
  read_tracking(r, c);
  read_audio_and_guide(r, c);
  read_update(r, c);
  read_calibration(r, *root, c);
  if (r.ok()) r.refuse_unread_keys();
  if (!r.ok()) return r.error();
  return c;
}

Result<BoardConfig> load_board_config(const std::filesystem::path& file) {
  auto text = read_file_text(file.string(), kMaxTextFileBytes);
  if (!text) return text.error();
  return parse_board_config(*text, file.string());
}

}  // namespace kiosk::firmware
