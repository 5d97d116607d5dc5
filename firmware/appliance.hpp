// The appliance: boot, then the fixed-period loop that runs visits forever (or for a set
// duration). Boot: board.toml -> content blobs -> HAL backends for this board -> planner,
// renderer, state machine, tracking -> the first frame drawn and presented -> READY to
// systemd. Each tick then runs the stages input, tracking hand-off, speech hand-off, state,
// planner, pose, render, present, and pings the watchdog. Everything a tick touches is
// allocated during boot; the tick allocates nothing (counted, see alloc_counter.hpp).
#pragma once

#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "board_config.hpp"
#include "content.hpp"
#include "core/result.hpp"
#include "guide_state_machine.hpp"
#include "stage_timer.hpp"

namespace kiosk::firmware {

struct ApplianceOptions {
  std::filesystem::path board = "board/sim/board.toml";
  std::filesystem::path content = "build/data";
  std::filesystem::path scenario;      // the sim board's script (required by sim backends)
  std::filesystem::path frames_out;    // PNG frames (and voice.wav) go here when set
  int frame_every = 1;                 // every Nth tick is written
  std::filesystem::path report;        // JSON report when set
  std::optional<double> duration_s;    // default: the scenario's, or forever without one
  bool fast = false;                   // simulated clock, ticks back to back
};

struct StateEntry {
  std::uint64_t tick = 0;
  GuideState state = GuideState::kAttract;
};

// How closely the fingertip followed one leg while tracing it.
struct LegTrace {
  int trace_ticks = 0;
  double distance_sum_mm = 0;
  double distance_max_mm = 0;
  double mean_mm() const { return trace_ticks ? distance_sum_mm / trace_ticks : 0; }
};

inline constexpr int kMaxLegsReported = 32;

struct Visit {
  int destination = -1;
  int legs_total = 0;
  int legs_explained = 0;    // legs whose tracing was started
  bool completed = false;    // the explanation ran to its end
  std::uint64_t start_tick = 0;
  std::array<LegTrace, kMaxLegsReported> legs{};
};

// The sim board only: the tracked visitor against the scenario's true position, on ticks when
// the visitor has been standing still for half a second (walking adds the smoothing's lag).
struct TrackingTruth {
  int samples = 0;
  double error_sum_cm = 0;
  double error_max_cm = 0;
};

struct RunReport {
  double first_frame_ms = 0;
  std::vector<std::pair<std::string, double>> boot_ms;  // phase -> ms since process start
  std::uint64_t ticks = 0;
  std::uint64_t overruns = 0;
  std::uint64_t skipped_periods = 0;
  std::uint64_t heap_allocations_in_ticks = 0;
  std::vector<StateEntry> states;
  std::array<StageSummary, kStageCount> stages{};
  std::vector<Visit> visits;
  double tracking_max_us = 0;
  TrackingTruth tracking_truth;
  struct SpeechEntry {
    std::uint64_t tick = 0;
    int destination = -1;  // -1: rejected
    float confidence = 0;
  };
  std::vector<SpeechEntry> speech_events;
  std::size_t sentences_spoken = 0;
  bool voice_ready = false, speech_ready = false;
  std::string speech_error;
  std::uint64_t tracking_frames = 0;
  std::uint64_t watchdog_pings = 0;
  double wall_s = 0;
  std::string board, device;
};

struct ApplianceParts;  // appliance_parts.hpp

// Set from a signal handler (SIGTERM, SIGINT): the loop ends after the current tick.
void request_stop();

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

Status write_report_json(const RunReport& report, const std::filesystem::path& file, const Content& content);

}  // namespace kiosk::firmware
