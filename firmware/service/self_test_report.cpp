#include "firmware/service/self_test_report.hpp"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "core/file_io.hpp"

namespace kiosk::firmware {
namespace {

// dBFS as JSON: -inf (digital silence) is null.
nlohmann::json dbfs(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json part_json(const PartReport& p) { return {{"result", part_result_name(p.result)}, {"detail", p.detail}}; }

void append_part(std::string& out, const char* name, const PartReport& p) {
  char line[64];
  std::snprintf(line, sizeof line, "%-11s %-7s ", name, part_result_name(p.result));
  out += line + p.detail + "\n";
}

}  // namespace

const char* part_result_name(PartResult r) {
  switch (r) {
    case PartResult::kOk:
      return "ok";
    case PartResult::kFailed:
      return "failed";
    case PartResult::kAbsent:
      return "absent";
  }
  return "?";
}

bool SelfTestReport::ok() const {
  for (const PartReport* p : {&display, &speaker, &microphone, &depth, &buttons})
    if (p->result == PartResult::kFailed) return false;
  return true;
}

std::string self_test_text(const SelfTestReport& r) {
  std::string out = "self-test on board \"" + r.board + "\"" + (r.device.empty() ? "" : " (" + r.device + ")") + "\n";
  append_part(out, "display", r.display);
  append_part(out, "speaker", r.speaker);
  append_part(out, "microphone", r.microphone);
  append_part(out, "depth", r.depth);
  append_part(out, "buttons", r.buttons);
  out += r.ok() ? "self-test: every part the board has works\n" : "self-test: FAILED\n";
  return out;
}

std::string self_test_json(const SelfTestReport& r) {
  nlohmann::json display = part_json(r.display);
  display["frames_presented"] = r.display_stats.frames_presented;
  display["frames_shown"] = r.display_stats.frames_shown;
  display["width_px"] = r.width_px;
  display["height_px"] = r.height_px;
  nlohmann::json speaker = part_json(r.speaker);
  speaker["tone_hz"] = r.tone_hz;
  speaker["tone_s"] = r.tone_s;
  speaker["tone_rms_dbfs"] = r.tone_rms_dbfs;
  nlohmann::json mic = part_json(r.microphone);
  mic["rms_dbfs"] = dbfs(r.mic_rms_dbfs);
  mic["peak_dbfs"] = dbfs(r.mic_peak_dbfs);
  mic["seconds"] = r.mic_seconds;
  nlohmann::json depth = part_json(r.depth);
  depth["frames"] = r.depth_frames;
  depth["errors"] = r.depth_errors;
  depth["person"] = nullptr;
  if (r.person)
    depth["person"] = {
        {"x_m", r.person->x_m}, {"z_m", r.person->z_m}, {"in_zone", r.person->in_zone}, {"at_s", r.person->at_s}};
  nlohmann::json buttons = part_json(r.buttons);
  buttons["changed"] = nlohmann::json::object();
  for (const auto& [line, edges] : r.line_edges) buttons["changed"][line] = edges;
  const nlohmann::json doc = {
      {"self_test", {{"board", r.board}, {"device", r.device}, {"window_s", r.window_s}, {"ok", r.ok()}}},
      {"parts",
       {{"display", display}, {"speaker", speaker}, {"microphone", mic}, {"depth", depth}, {"buttons", buttons}}}};
  return doc.dump(2) + "\n";
}

Status write_self_test_json(const SelfTestReport& r, const std::filesystem::path& file) {
  return write_file_atomic(file.string(), self_test_json(r));
}

}  // namespace kiosk::firmware
