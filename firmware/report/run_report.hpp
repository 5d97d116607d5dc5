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
  std::vector<SpeechEntry> speech_events;
  std::size_t sentences_spoken = 0;
  bool voice_ready = false, speech_ready = false;
  std::string speech_error;
  std::uint64_t tracking_frames = 0;
  DepthOutages depth_outages;
  std::vector<LampEntry> lamps;
  std::uint64_t watchdog_pings = 0;
  double wall_s = 0;
  std::string board, device;
};

}  // namespace kiosk::firmware
