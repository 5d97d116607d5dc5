// The recognizer on the full held-out split (voices, speeds, carrier phrases and noise it was
// not tuned on), as issue 9's targets are stated: accuracy >= 0.97, rejection >= 0.80,
// RTF <= 0.05, end of utterance -> destination <= 300 ms. Counters, no assertions.
#include <benchmark/benchmark.h>

#include "map/map_view.hpp"
#include "speech/destination_speech.hpp"
#include "test_set.hpp"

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
BENCHMARK(BM_HeldOutSet)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_OpenerSet)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_ContractionSet)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace
