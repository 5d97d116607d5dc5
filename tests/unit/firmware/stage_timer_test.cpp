#include "firmware/loop/stage_timer.hpp"

#include <gtest/gtest.h>

#include <thread>

namespace kiosk::firmware {
namespace {

TEST(StageTimer, CountsSamplesAndBudgetOverruns) {
  std::array<double, kStageCount> budgets{};
  budgets.fill(1e9);
  budgets[static_cast<std::size_t>(Stage::kRender)] = 0.0;  // everything is over a zero budget
  StageTimer t(4, budgets);
  for (int i = 0; i < 10; ++i) {
    t.begin_tick();
    t.end(Stage::kInput);
    t.end(Stage::kRender);
  }
  const StageSummary input = t.summary(Stage::kInput), render = t.summary(Stage::kRender);
  EXPECT_EQ(input.samples, 10u);
  EXPECT_EQ(input.over_budget, 0u);
  EXPECT_EQ(render.over_budget, 10u);
  EXPECT_LE(input.p50_us, input.p99_us);
  EXPECT_LE(input.p99_us, input.max_us);
  EXPECT_EQ(t.summary(Stage::kPose).samples, 0u);
}

TEST(StageTimer, ALongerStageHasALargerMedianInTheSameRun) {
  std::array<double, kStageCount> budgets{};
  budgets.fill(1e9);
  StageTimer t(64, budgets);
  for (int i = 0; i < 20; ++i) {
    t.begin_tick();
    t.end(Stage::kInput);
    std::this_thread::sleep_for(std::chrono::microseconds(500));
    t.end(Stage::kPose);
  }
  EXPECT_GT(t.summary(Stage::kPose).p50_us, t.summary(Stage::kInput).p50_us);
}

}  // namespace
}  // namespace kiosk::firmware
