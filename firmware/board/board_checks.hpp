// BoardChecks: what only some boards can check or keep. A real board has no ground truth and
// records nothing, so every hook does nothing; the sim board (board_sim.cpp) knows where its
// scripted visitor really stands and records the speaker into a WAV beside the frames.
#pragma once

#include <cstdint>
#include <filesystem>

#include "core/result.hpp"
#include "firmware/report/run_report.hpp"
#include "firmware/workers/visitor_snapshot.hpp"

namespace kiosk::firmware {

class BoardChecks {
 public:
  virtual ~BoardChecks() = default;
  // The loop's t = 0 on the board's clock (its first period, the guide ready), once: a
  // scripted board plays its script from there (the sim: every backend's scenario time).
  virtual void script_starts(std::int64_t /*start_ns*/) {}
  // Each tick's tracked visitor at now_s (seconds since the loop began).
  virtual void tracked(double /*now_s*/, const VisitorSnapshot& /*visitor*/) {}
  // The tracked position against the truth, where the board knows it.
  virtual TrackingTruth tracking_truth() const { return {}; }
  // Content bundles the board delivers (the sim: a scenario's [[event]] bundle = ...): the next
  // one due by now_s, each once, or null. Called between ticks, never inside one.
  virtual const std::filesystem::path* bundle_due(double /*now_s*/) { return nullptr; }
  virtual bool delivers_bundles() const { return false; }
  // After the run: what the board recorded goes into `dir` (the sim: voice.wav).
  virtual Status save_recordings(const std::filesystem::path& /*dir*/) { return {}; }
};

}  // namespace kiosk::firmware
