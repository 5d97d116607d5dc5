// Per-stage timing of the loop without allocation: each stage keeps its durations in a ring
// sized before the first tick (the last `capacity` ticks), plus the running max and how many
// ticks went over the stage's budget. Durations are CPU wall time on the steady clock, also in
// --fast runs (where the loop's own clock is simulated).
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <string_view>
#include <vector>

namespace kiosk::firmware {

enum class Stage : std::uint8_t {
  kInput,
  kTracking,
  kSpeech,
  kState,
  kPlanner,
  kPose,
  kVoice,
  kRender,
  kPresent,
  kCount
};
inline constexpr std::size_t kStageCount = static_cast<std::size_t>(Stage::kCount);
std::string_view stage_name(Stage s);  // "input", "tracking", ...

struct StageSummary {
  double p50_us = 0, p99_us = 0, max_us = 0, budget_us = 0;
  std::uint64_t samples = 0, over_budget = 0;
};

class StageTimer {
 public:
  using clock = std::chrono::steady_clock;

  StageTimer(std::size_t capacity, std::array<double, kStageCount> budgets_us);

  void begin_tick() { mark_ = clock::now(); }
  // Ends `stage` now: the time since the last mark goes to it.
  void end(Stage stage);

  // Percentiles over the kept samples (sorts a copy: call after the loop).
  StageSummary summary(Stage stage) const;

 private:
  struct Series {
    std::vector<float> us;
    std::size_t next = 0, count = 0;
    double max_us = 0;
    std::uint64_t total = 0, over = 0;
  };
  std::array<Series, kStageCount> series_;
  std::array<double, kStageCount> budgets_us_;
  clock::time_point mark_;
};

}  // namespace kiosk::firmware
