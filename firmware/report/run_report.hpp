// What one run of the appliance did, for the JSON report (report_json.cpp) and the tests:
// boot phases, ticks and overruns, states entered, visits and how closely the fingertip
// followed each leg, what speech heard, the workers' figures. Filled by ReportRecorder
// (report_recorder.hpp) from the Guide's events; every vector is reserved before the loop.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "firmware/guide/guide_state_machine.hpp"
#include "firmware/report/depth_outages.hpp"
#include "firmware/report/view_stats.hpp"
#include "firmware/loop/stage_timer.hpp"

namespace kiosk::firmware {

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
  int legs_explained = 0;  // legs whose tracing was started
  bool completed = false;  // the explanation ran to its end
  std::uint64_t start_tick = 0;
  std::array<LegTrace, kMaxLegsReported> legs{};
};

// A board that knows the truth (the sim): the tracked visitor against the scripted position,
// on ticks when the visitor has been standing still for half a second.
struct TrackingTruth {
  int samples = 0;
  double error_sum_cm = 0;
  double error_max_cm = 0;
};

struct SpeechEntry {
  std::uint64_t tick = 0;
  int destination = -1;  // -1: rejected
  float confidence = 0;
};

// A lamp of the board (hal::OutputLines) over the run: as the guide drove it.
struct LampEntry {
  std::string name;
  std::uint32_t switched_on = 0;
  double on_s = 0;
};

// What the display did over the run (hal::DisplayStats, whatever the backend).
struct DisplayReport {
  std::uint64_t frames_presented = 0;
  std::uint64_t frames_shown = 0;  // reached the screen (KMS: flips completed)
  std::uint64_t flips_missed = 0;
  std::uint64_t frames_dropped_outage = 0;
  std::uint64_t outages = 0;  // projector unplugged, DRM master lost
  double outage_s = 0;
  double first_shown_ms = -1;  // process start -> the first frame on screen; -1: none
};

// One hot swap, as the report keeps it.
struct ContentSwapEntry {
  std::uint64_t tick = 0;     // the first tick on the new content
  std::uint64_t version = 0;  // the content version now running
  std::string slot;           // "a", "b", "factory"
  // From when the swap could begin (the attract state's first tick, or the build's arrival
  // when that came later) to the swap: the strings' preparation and the wait for the next tick.
  double after_attract_s = 0;  // clock time
  double ready_to_swap_s = 0;  // from the build's arrival to the swap (the visit's end waited for)
  double build_s = 0;          // the loader's wall time (map, validate, plan, Guide, voice, grammar)
  std::string health;          // "passed", or why it failed (then rolled back)
};

struct RunReport {
  double first_frame_ms = 0;
  std::vector<std::pair<std::string, double>> boot_ms;  // phase -> ms since process start
  std::uint64_t ticks = 0;
  std::uint64_t overruns = 0;
  std::uint64_t skipped_periods = 0;
  std::uint64_t heap_allocations_in_ticks = 0;
  std::uint64_t log_events_dropped = 0;  // the event log's queue was full (service/event_logger.hpp)
  std::vector<StateEntry> states;
  std::array<StageSummary, kStageCount> stages{};
  std::vector<Visit> visits;
  ViewStats view;  // how the guide looked to the visitor (issue 22)
  double tracking_max_us = 0;
  TrackingTruth tracking_truth;
  std::vector<SpeechEntry> speech_events;
  std::size_t sentences_spoken = 0;
  bool voice_ready = false, speech_ready = false;
  std::string speech_error;
  std::uint64_t tracking_frames = 0;
  DepthOutages depth_outages;
  std::vector<LampEntry> lamps;
  std::uint64_t watchdog_pings = 0;
  DisplayReport display;
  double wall_s = 0;
  std::string board, device;
  std::vector<ContentSwapEntry> content_swaps;  // hot swaps of content (firmware/update)
  std::string content_update_json;              // the slots' state at the end (empty: updates off)
};

}  // namespace kiosk::firmware
