// The recognizer on the full held-out split (voices, speeds, carrier phrases and noise it was
// not tuned on), as issue 9's targets are stated: accuracy >= 0.97, rejection >= 0.80,
// RTF <= 0.05, end of utterance -> destination <= 300 ms. Counters, no assertions.
#include <benchmark/benchmark.h>

#include "map/map_view.hpp"
#include "speech/destination_speech.hpp"
#include "test_set.hpp"
#include "visitor_sim.hpp"

namespace {

using namespace kiosk::speech;

const std::string kMap = std::string(KIOSK_BUILD_DIR) + "/data/map.blob";
const std::string kSetDir = std::string(KIOSK_BUILD_DIR) + "/speech_bench_set";

// One split of the full set, scored as issue 9's targets are stated.
void score_split(benchmark::State& state, const std::string& split) {
  auto map = kiosk::map::MapFile::open(kMap);
  if (!map) return state.SkipWithError(map.error().message.c_str());
  auto manifest = ensure_test_set(std::string(KIOSK_SOURCE_DIR) + "/tools/speech/make_test_set.sh",
                                  std::string(KIOSK_BUILD_DIR) + "/bin/listen", kMap, kSetDir, false);
  if (!manifest) return state.SkipWithError(manifest.error().message.c_str());
  auto items = read_manifest(*manifest, split);
  if (!items) return state.SkipWithError(items.error().message.c_str());
  const auto dests = destination_speech(map->view());
  auto recognizer = Recognizer::create(RecognizerConfig{}, dests);
  if (!recognizer) return state.SkipWithError(recognizer.error().message.c_str());
  Score s;
  double wall_s = 0.0;
  for (auto _ : state) {
    auto outcomes = run_items(**recognizer, dests, *items);
    if (!outcomes) return state.SkipWithError(outcomes.error().message.c_str());
    s = score(*outcomes);
    wall_s = 0.0;
    for (const Outcome& o : *outcomes) wall_s += o.selection.wall_s;
  }
  state.counters["accuracy"] = s.accuracy();
  if (s.oog_total) state.counters["rejection"] = s.rejection();
  state.counters["wrong_destination"] = s.in_total ? double(s.in_wrong) / s.in_total : 0.0;
  state.counters["rtf_cpu"] = s.rtf();
  state.counters["rtf_wall"] = s.audio_s > 0 ? wall_s / s.audio_s : 0.0;
  state.counters["latency_p50_ms"] = s.latency_percentile_ms(0.5);
  state.counters["latency_p95_ms"] = s.latency_percentile_ms(0.95);
  state.counters["latency_max_ms"] = s.latency_percentile_ms(1.0);
  state.counters["in_grammar"] = s.in_total;
  state.counters["out_of_grammar"] = s.oog_total;
  state.counters["audio_s"] = s.audio_s;
}

void BM_HeldOutSet(benchmark::State& state) { score_split(state, "held"); }
// Requests opened politely ("excuse me, where is ..."): no target of its own; reported beside.
void BM_OpenerSet(benchmark::State& state) { score_split(state, "opener"); }
// Requests in contracted carriers ("I'd like to go to the ..."): reported beside too.
void BM_ContractionSet(benchmark::State& state) { score_split(state, "contraction"); }
// Task success (issue 24): simulated visitors through the recognizer, the echo canceller and
// the state machine (tests/integration/speech_task/visitor_sim.hpp), every destination.
// Args: voices (0: the two the settings were tuned on, 1: the seven held-out ones, four of
// them accents nobody tuned on), echo (0: none, 1: the guide's echo cancelled, 2: not).
void BM_TaskSuccess(benchmark::State& state) {
  auto map = kiosk::map::MapFile::open(kMap);
  if (!map) return state.SkipWithError(map.error().message.c_str());
  const auto dests = destination_speech(map->view());
  auto recognizer = Recognizer::create(RecognizerConfig{}, dests);
  if (!recognizer) return state.SkipWithError(recognizer.error().message.c_str());
  auto canceller = kiosk::audio::EchoCanceller::create({});
  if (!canceller) return state.SkipWithError(canceller.error().message.c_str());
  sim::SimConfig config;
  config.echo = state.range(1) != 0;
  config.cancel_echo = state.range(1) == 1;
  const auto visitors = state.range(0) == 0 ? sim::tuned_visitors() : sim::held_visitors();
  std::vector<std::int32_t> targets;
  for (std::size_t i = 0; i < dests.size(); ++i) targets.push_back(std::int32_t(i));
  sim::TaskScore s;
  for (auto _ : state) {
    auto score = sim::run_visits(**recognizer, **canceller, dests, visitors, targets, config);
    if (!score) return state.SkipWithError(score.error().message.c_str());
    s = *score;
  }
  state.counters["visits"] = s.visits;
  state.counters["right_within_2_turns"] = s.success_within_2();
  state.counters["right_ever"] = s.visits ? double(s.right) / s.visits : 0.0;
  state.counters["wrong_explained"] = s.wrong_share();
  state.counters["mean_turns"] = s.mean_turns();
  state.counters["mean_utterances"] = s.visits ? s.utterances_sum / s.visits : 0.0;
  state.counters["time_to_destination_s"] = s.mean_seconds();
  state.counters["rtf_cpu"] = s.audio_s > 0 ? s.recognizer_cpu_s / s.audio_s : 0.0;
  state.counters["aec_core_share"] = s.audio_s > 0 ? s.canceller_cpu_s / s.audio_s : 0.0;
  state.counters["latency_p50_ms"] = s.latency_percentile_ms(0.5);
  state.counters["latency_p95_ms"] = s.latency_percentile_ms(0.95);
  state.counters["latency_max_ms"] = s.latency_percentile_ms(1.0);
}

BENCHMARK(BM_TaskSuccess)
    ->Args({1, 1})
    ->Args({0, 1})
    ->Args({1, 0})
    ->Args({1, 2})
    ->Iterations(1)
    ->Unit(benchmark::kSecond);
BENCHMARK(BM_HeldOutSet)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_OpenerSet)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_ContractionSet)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace
