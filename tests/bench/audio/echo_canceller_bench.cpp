// The echo canceller's cost at 16 kHz: one second of microphone + reference per iteration, so
// the time per iteration over one second is the share of one core (issue 24: <= 0.10).
// Counters: core_share, erle_db (on the synthetic echo path, last 3 of 8 s). No assertions.
#include <benchmark/benchmark.h>

#include <cmath>

#include "audio/echo_canceller.hpp"
#include "echo_path.hpp"

namespace {

using namespace kiosk::audio;

void run_canceller(benchmark::State& state, bool residual) {
  EchoCancellerConfig c;
  c.residual_suppression = residual;
  c.filter_ms = std::int32_t(state.range(0));
  auto aec = EchoCanceller::create(c);
  if (!aec) return state.SkipWithError(aec.error().message.c_str());
  const std::size_t rate = 16000;
  const auto played = testing::speech_like(8 * rate, 1);
  const auto mic = testing::to_pcm(testing::echo_of(played, testing::EchoPath{}));
  std::vector<std::int16_t> out(mic.size());
  const std::size_t n = std::size_t((*aec)->frame_samples());
  std::size_t at = 0;
  for (auto _ : state) {  // one second a pass, looping over the 8 s recording
    for (std::size_t k = 0; k < rate; k += n, at = (at + n) % mic.size()) {
      auto s = (*aec)->process(std::span(mic).subspan(at, n), std::span(played).subspan(at, n),
                               std::span(out).subspan(at, n));
      benchmark::DoNotOptimize(s);
    }
  }
  state.counters["core_share"] =
      benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  // ERLE on a fresh canceller over the whole recording.
  auto fresh = EchoCanceller::create(c);
  for (std::size_t k = 0; k + n <= mic.size(); k += n)
    (void)(*fresh)->process(std::span(mic).subspan(k, n), std::span(played).subspan(k, n),
                            std::span(out).subspan(k, n));
  state.counters["erle_db"] = 10 * std::log10(testing::energy(std::span<const std::int16_t>(mic), 5 * rate) /
                                              testing::energy(std::span<const std::int16_t>(out), 5 * rate));
}

void BM_EchoCanceller(benchmark::State& state) { run_canceller(state, false); }
void BM_EchoCancellerWithResidualSuppression(benchmark::State& state) { run_canceller(state, true); }
BENCHMARK(BM_EchoCanceller)->Arg(64)->Arg(128)->Arg(256)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EchoCancellerWithResidualSuppression)->Arg(128)->Unit(benchmark::kMillisecond);

}  // namespace
