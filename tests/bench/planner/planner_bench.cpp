// Planner speed on the default content: one leg planned (two eq. (1) queries and two graph
// searches), and one tick of pose update (decode, blend, correction IK, gaze, FK).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>

#include "../../integration/planner/default_content.hpp"
#include "planner/guide_player.hpp"

namespace {

using namespace kiosk;

const Eigen::Vector3f kVisitor(0.6f, 0.0f, 1.5f);

std::unique_ptr<planner::GuidePlayer> player() {
  return planner::GuidePlayer::create(testing::default_content().motion).value();
}

// start_route plans the first leg; every iteration starts a route from where playback is.
void BM_PlanOneLeg(benchmark::State& state) {
  auto p = player();
  std::vector<std::vector<planner::BoardSegment>> routes;
  for (std::uint32_t d = 0; d < 8; ++d) routes.push_back(testing::route_to(d));
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(p->start_route(routes[i++ % routes.size()], kVisitor));
    state.PauseTiming();
    for (int t = 0; t < 5; ++t) p->tick(kVisitor);
    state.ResumeTiming();
  }
}
BENCHMARK(BM_PlanOneLeg)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(false);

// Every leg of the routes to every destination, for three visitors, each timed on its own
// (start_route plans the first leg, plan_ahead the others; ticks in between, as in playback,
// so the search's memory is as cold as it would be): the per-leg p50 and p99.
void BM_PlanEveryLeg(benchmark::State& state) {
  auto p = player();
  std::size_t destinations = testing::default_content().map.view().destinations().size();
  const Eigen::Vector3f visitors[] = {{0.6f, 0.0f, 1.5f}, {-0.4f, 0.0f, 1.2f}, {1.6f, 0.0f, 2.0f}};
  std::vector<double> leg_us;
  for (auto _ : state) {
    for (std::uint32_t d = 0; d < destinations; ++d) {
      auto legs = testing::route_to(d);
      for (const auto& visitor : visitors) {
        auto t = std::chrono::steady_clock::now();
        if (!p->start_route(legs, visitor)) continue;
        leg_us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t).count());
        for (int tick = 0; tick < 60 * 30 && p->explaining(); ++tick) {
          std::size_t planned = p->planned_legs();
          t = std::chrono::steady_clock::now();
          p->plan_ahead();
          if (p->planned_legs() > planned)
            leg_us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t).count());
          p->tick(visitor);
        }
      }
    }
  }
  std::sort(leg_us.begin(), leg_us.end());
  auto at = [&](double q) {
    return leg_us.empty() ? 0.0 : leg_us[std::min(leg_us.size() - 1, std::size_t(q * leg_us.size()))];
  };
  state.counters["legs"] = static_cast<double>(leg_us.size());
  state.counters["leg_p50_us"] = at(0.5);
  state.counters["leg_p99_us"] = at(0.99);
  state.counters["leg_max_us"] = leg_us.empty() ? 0.0 : leg_us.back();
}
BENCHMARK(BM_PlanEveryLeg)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_TickFull(benchmark::State& state) {
  auto p = player();
  auto legs = testing::route_to(4);
  for (auto _ : state) {
    if (!p->explaining()) {
      state.PauseTiming();
      (void)p->start_route(legs, kVisitor);
      state.ResumeTiming();
    }
    state.PauseTiming();
    p->plan_ahead();
    state.ResumeTiming();
    p->tick(kVisitor);
    benchmark::DoNotOptimize(p->output().fingertip_world_m);
  }
}
BENCHMARK(BM_TickFull)->Unit(benchmark::kMicrosecond);

}  // namespace
