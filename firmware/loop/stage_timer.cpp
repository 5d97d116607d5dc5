#include "firmware/loop/stage_timer.hpp"

#include <algorithm>

namespace kiosk::firmware {

std::string_view stage_name(Stage s) {
  static constexpr std::array<std::string_view, kStageCount> kNames{"input", "tracking", "speech", "state",  "planner",
                                                                    "pose",  "voice",    "render", "present"};
  return kNames[static_cast<std::size_t>(s)];
}

StageTimer::StageTimer(std::size_t capacity, std::array<double, kStageCount> budgets_us) : budgets_us_(budgets_us) {
  for (Series& s : series_) s.us.assign(capacity, 0.0f);
  mark_ = clock::now();
}

void StageTimer::end(Stage stage) {
  const clock::time_point now = clock::now();
  const double us = std::chrono::duration<double, std::micro>(now - mark_).count();
  mark_ = now;
  Series& s = series_[static_cast<std::size_t>(stage)];
  s.us[s.next] = static_cast<float>(us);
  s.next = (s.next + 1) % s.us.size();
  s.count = std::min(s.count + 1, s.us.size());
  s.max_us = std::max(s.max_us, us);
  ++s.total;
  if (us > budgets_us_[static_cast<std::size_t>(stage)]) ++s.over;
}

StageSummary StageTimer::summary(Stage stage) const {
  const Series& s = series_[static_cast<std::size_t>(stage)];
  StageSummary out;
  out.budget_us = budgets_us_[static_cast<std::size_t>(stage)];
  out.samples = s.total;
  out.over_budget = s.over;
  out.max_us = s.max_us;
  if (s.count == 0) return out;
  std::vector<float> sorted(s.us.begin(), s.us.begin() + static_cast<std::ptrdiff_t>(s.count));
  std::sort(sorted.begin(), sorted.end());
  auto at = [&](double q) {
    return sorted[std::min(sorted.size() - 1, static_cast<std::size_t>(q * (sorted.size() - 1) + 0.5))];
  };
  out.p50_us = at(0.50);
  out.p99_us = at(0.99);
  return out;
}

}  // namespace kiosk::firmware
