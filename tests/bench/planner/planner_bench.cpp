// Planner speed on the default content: one leg planned (two eq. (1) queries and two graph
// searches), and one tick of pose update (decode, blend, correction IK, gaze, FK).
#include <benchmark/benchmark.h>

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
