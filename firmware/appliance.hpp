// The appliance: boot, then the fixed-period loop that runs visits forever (or for a set
// duration). Boot: board.toml -> content blobs -> the board's HAL backends (board/) -> the
// Guide (guide/), tracking and renderer -> the first frame drawn and presented -> READY to
// systemd. Each tick then runs the stages input, tracking hand-off, speech hand-off, state,
// planner, pose, voice, render, present, and pings the watchdog. Everything a tick touches is
// allocated during boot; the tick allocates nothing (counted, see loop/alloc_counter.hpp).
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>

#include "core/result.hpp"
#include "firmware/appliance_update.hpp"
#include "firmware/guide/content.hpp"
#include "firmware/report/run_report.hpp"
#include "firmware/service/log_sink.hpp"
#include "firmware/service/system_paths.hpp"

namespace kiosk::firmware {

struct ApplianceOptions {
  // Not given: beside the program, else the system paths (service/system_paths.hpp).
  std::filesystem::path board = default_board_file();
  std::filesystem::path content = default_content_dir();
  std::filesystem::path scenario;    // the sim board's script (required by sim backends)
  std::filesystem::path frames_out;  // PNG frames (and voice.wav) go here when set
  int frame_every = 1;               // every Nth tick is written
  std::filesystem::path report;      // JSON report when set
  std::optional<double> duration_s;  // default: the scenario's, or forever without one
  bool fast = false;                 // simulated clock, ticks back to back
  bool calibrate = false;            // a projector calibration session first (firmware/calibration/)
  ApplianceUpdateOptions update;     // A/B content slots and the update agent (off by default)
  // Where the event log goes; null: default_log_sink() (the journal under systemd, else stderr).
  std::shared_ptr<LogSink> log_sink;
  // Told the visit's t = 0 (start_ns on the board's clock: the loop's first period, after the
  // first frame and the preparation; the scenario's origin) once, as the loop begins: a test that
  // scripts a device beside the appliance (an emulated sensor) starts its scene there.
  std::function<void(std::int64_t start_ns)> on_loop_start;
};

// Set from a signal handler (SIGTERM, SIGINT): the loop ends after the current tick.
void request_stop();

struct ApplianceParts;  // appliance_parts.hpp

class Appliance {
 public:
  // Boots; `process_start_ns` (CLOCK_MONOTONIC) is where first_frame_ms counts from.
  static Result<std::unique_ptr<Appliance>> boot(const ApplianceOptions& options, std::int64_t process_start_ns);
  ~Appliance();
  Appliance(const Appliance&) = delete;
  Appliance& operator=(const Appliance&) = delete;

  // Runs the loop until the duration is over or a stop is requested; returns the report.
  Result<RunReport> run();
  const Content& content() const;

 private:
  explicit Appliance(std::unique_ptr<ApplianceParts> parts);
  std::unique_ptr<ApplianceParts> parts_;
};

}  // namespace kiosk::firmware
