// What `guide-appliance --self-test` found, part by part: ok (what was measured), failed (why)
// or absent (the board has none). As text for the operator's terminal and as JSON (--report).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/result.hpp"
#include "hal/display.hpp"

namespace kiosk::firmware {

enum class PartResult { kOk, kFailed, kAbsent };
const char* part_result_name(PartResult r);  // "ok", "failed", "absent"

struct PartReport {
  PartResult result = PartResult::kAbsent;
  std::string detail;  // ok: what was measured; failed: why; absent: which board.toml key says so
  void ok(std::string what) { result = PartResult::kOk, detail = std::move(what); }
  void failed(std::string why) { result = PartResult::kFailed, detail = std::move(why); }
  void absent(std::string why) { result = PartResult::kAbsent, detail = std::move(why); }
};

struct PersonSeen {
  float x_m = 0, z_m = 0;  // world floor position
  bool in_zone = false;    // inside board.toml's interaction zone
  double at_s = 0;         // seconds into the test
};

struct SelfTestReport {
  std::string board;   // board.toml's name
  std::string device;  // the display's description
  double window_s = 0;

  PartReport display;
  hal::DisplayStats display_stats;
  int width_px = 0, height_px = 0;

  PartReport speaker;
  double tone_hz = 0, tone_s = 0, tone_rms_dbfs = 0;

  PartReport microphone;
  double mic_rms_dbfs = 0, mic_peak_dbfs = 0;  // -inf: digital silence
  double mic_seconds = 0;                      // how much audio the measure got

  PartReport depth;
  std::uint64_t depth_frames = 0, depth_errors = 0;
  std::optional<PersonSeen> person;  // the nearest person of the last frame that saw anyone

  PartReport buttons;
  std::vector<std::pair<std::string, int>> line_edges;  // the lines that changed: name, edges

  // Every part the board has worked.
  bool ok() const;
};

std::string self_test_text(const SelfTestReport& r);
std::string self_test_json(const SelfTestReport& r);
Status write_self_test_json(const SelfTestReport& r, const std::filesystem::path& file);

}  // namespace kiosk::firmware
