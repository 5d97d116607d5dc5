// Synthesis of leg sentences as tools/route writes them (English), one at a time and a
// 4-leg route at once, with the real-time factor; and the per-tick lookups.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "voice/voice_synth.hpp"

namespace kiosk::voice {
namespace {

const std::vector<std::string> kLegs = {
    "From here, go straight for about 140 m, then turn right.",
    "Go straight for about 120 m past Main Library, then turn left.",
    "Go straight for about 60 m, then turn slightly right.",
    "Go straight for about 50 m, and Student Cafeteria is in front of you.",
};

void report(benchmark::State& state, double audio_s, std::size_t sentences) {
  state.counters["audio_s"] = benchmark::Counter(audio_s / double(sentences));
  // Seconds of synthesis per second of audio (smaller is faster).
  state.counters["rtf"] = benchmark::Counter(
      audio_s / double(sentences), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_SynthesiseOneLeg(benchmark::State& state) {
  auto synth = VoiceSynth::create();
  if (!synth) return state.SkipWithError(synth.error().message.c_str());
  const std::string& text = kLegs[1];
  double audio_s = 0;
  for (auto _ : state) {
    auto u = synth->synthesise(text);
    if (!u) return state.SkipWithError(u.error().message.c_str());
    audio_s = u->duration_s();
    benchmark::DoNotOptimize(u->samples.data());
  }
  report(state, audio_s, 1);
}
BENCHMARK(BM_SynthesiseOneLeg)->Unit(benchmark::kMillisecond);

void BM_SynthesiseRouteOfFourLegs(benchmark::State& state) {
  auto synth = VoiceSynth::create();
  if (!synth) return state.SkipWithError(synth.error().message.c_str());
  double audio_s = 0;
  for (auto _ : state) {
    auto set = synth->synthesise_all(kLegs);
    if (!set) return state.SkipWithError(set.error().message.c_str());
    audio_s = 0;
    for (const Utterance& u : set->utterances) audio_s += u.duration_s();
    benchmark::DoNotOptimize(set->utterances.data());
  }
  state.counters["audio_s"] = benchmark::Counter(audio_s);
}
BENCHMARK(BM_SynthesiseRouteOfFourLegs)->Unit(benchmark::kMillisecond);

// What a tick does: the mouth and the subtitle prefix at some time.
void BM_MouthAndPrefixLookup(benchmark::State& state) {
  auto synth = VoiceSynth::create();
  if (!synth) return state.SkipWithError(synth.error().message.c_str());
  auto u = synth->synthesise(kLegs[1]);
  if (!u) return state.SkipWithError(u.error().message.c_str());
  double t = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(mouth_openness(*u, t));
    benchmark::DoNotOptimize(spoken_prefix(*u, t).size());
    t = t > u->duration_s() ? 0 : t + 0.0333;
  }
}
BENCHMARK(BM_MouthAndPrefixLookup);

}  // namespace
}  // namespace kiosk::voice
