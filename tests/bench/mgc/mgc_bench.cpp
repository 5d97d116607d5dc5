// The distance matrix of the default explain state (build/data/capture, from the performer):
// fast (Gram tiles, threads) vs the plain per-pair reference on a subset, per pair, measured in
// the same run; the counter speedup_vs_reference is their ratio. Never asserts timings.
#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>

#include "mgc/compile.hpp"
#include "mgc/dataset_import.hpp"

namespace {

using namespace kiosk::mgc;

struct Explain {
  StatePoses poses;
  bool ok = false;
};

const Explain& explain() {
  static Explain e = [] {
    Explain out;
    const std::string path = std::string(KIOSK_BUILD_DIR) + "/data/capture/dataset.toml";
    if (!std::filesystem::exists(path)) return out;
    auto set = import_dataset_file(path);
    if (!set || set->explain_state < 0) return out;
    std::vector<std::uint32_t> frames;
    for (std::uint32_t f = 0; f < set->frame_count(); ++f)
      if (set->state[f] == set->explain_state) frames.push_back(f);
    out.poses = state_poses(*set, world_joint_positions(*set), frames,
                            std::vector<double>(static_cast<std::size_t>(set->joint_count()), 1.0));
    out.ok = true;
    return out;
  }();
  return e;
}

void BM_ExplainDistanceFast(benchmark::State& state) {
  if (!explain().ok) return state.SkipWithError("no build/data/capture/dataset.toml");
  DistanceOptions o;
  o.threads = static_cast<int>(state.range(0));
  o.align_2d = state.range(1) != 0;
  DistanceStats stats;
  for (auto _ : state) benchmark::DoNotOptimize(find_local_minima(explain().poses, o, &stats));
  state.counters["frames"] = explain().poses.rows();
  state.counters["ns_per_pair"] =
      benchmark::Counter(static_cast<double>(stats.pairs_evaluated) * 1e-9,
                         benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_ExplainDistanceFast)
    ->Args({1, 0})
    ->Args({2, 0})
    ->Args({2, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(2);

// Reference on the first 600 frames vs fast on the whole state, both per pair, same run.
void BM_SpeedupVsReference(benchmark::State& state) {
  if (!explain().ok) return state.SkipWithError("no build/data/capture/dataset.toml");
  DistanceOptions o;
  o.threads = 2;
  const int subset = 600;
  double ratio = 0, ref_ns = 0, fast_ns = 0;
  for (auto _ : state) {
    auto t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(reference_local_minima(explain().poses, o, subset));
    auto t1 = std::chrono::steady_clock::now();
    DistanceStats stats;
    benchmark::DoNotOptimize(find_local_minima(explain().poses, o, &stats));
    auto t2 = std::chrono::steady_clock::now();
    ref_ns = std::chrono::duration<double, std::nano>(t1 - t0).count() / (double(subset) * subset);  // full square
    fast_ns = std::chrono::duration<double, std::nano>(t2 - t1).count() / double(stats.pairs_evaluated);
    ratio = ref_ns / fast_ns;
  }
  state.counters["reference_ns_per_pair"] = ref_ns;
  state.counters["fast_ns_per_pair"] = fast_ns;
  state.counters["speedup_vs_reference"] = ratio;
}
BENCHMARK(BM_SpeedupVsReference)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

}  // namespace
