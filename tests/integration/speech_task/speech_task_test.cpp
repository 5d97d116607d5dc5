// Task success on a reduced set of simulated visitors (two held-out voices, one of them an
// accent nobody tuned on, at 160 wpm, every 5th destination of the campus map: 10 visits):
// nobody may ever be explained a wrong destination, and most must get theirs within two
// requests. speech_task_held_sweep (label slow) runs this test over the seven held-out voices
// at every destination (SIM_HELD=1 SIM_ALL=1, 154 visits); bench_speech the full sweep with
// and without the echo canceller. Knobs for a look by hand: SIM_STEP=N (every Nth
// destination), SIM_TARGETS=N (the first N of them), SIM_ONLY=i (destination i only), SIM_VOICE=name (one voice only),
// SIM_VERBOSE=1 (every visit's log), SIM_ECHO=0 (no echo path), SIM_AEC=0 (echo not
// cancelled), SIM_RES=1 (speexdsp's residual echo suppressor on).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "map/map_view.hpp"
#include "speech/destination_speech.hpp"
#include "visitor_sim.hpp"

namespace kiosk::speech::sim {
namespace {

const std::string kMap = std::string(KIOSK_BUILD_DIR) + "/data/map.blob";

SimConfig sim_config() {
  SimConfig c;
  if (const char* e = std::getenv("SIM_ECHO")) c.echo = std::atoi(e) != 0;
  if (const char* e = std::getenv("SIM_AEC")) c.cancel_echo = std::atoi(e) != 0;
  return c;
}

TEST(SpeechTask, SimulatedVisitorsReachTheirDestinationAndNeverAWrongOne) {
  auto map = map::MapFile::open(kMap);
  ASSERT_TRUE(map.ok()) << map.error().message;
  const auto destinations = destination_speech(map->view());
  auto recognizer = Recognizer::create(RecognizerConfig{}, destinations);
  ASSERT_TRUE(recognizer.ok()) << recognizer.error().message;
  audio::EchoCancellerConfig aec;
  if (const char* e = std::getenv("SIM_RES")) aec.residual_suppression = std::atoi(e) != 0;
  auto canceller = audio::EchoCanceller::create(aec);
  ASSERT_TRUE(canceller.ok()) << canceller.error().message;
  std::vector<std::int32_t> targets;
  // every 5th destination (10 visits) unless SIM_STEP / SIM_ALL say otherwise
  std::size_t step = std::getenv("SIM_ALL") ? 1 : 5;
  if (const char* e = std::getenv("SIM_STEP")) step = std::size_t(std::max(1, std::atoi(e)));
  for (std::size_t i = 0; i < destinations.size(); i += step) targets.push_back(std::int32_t(i));
  if (const char* e = std::getenv("SIM_ONLY")) targets = {std::int32_t(std::atoi(e))};
  if (const char* n = std::getenv("SIM_TARGETS")) targets.resize(std::min(targets.size(), std::size_t(std::atoi(n))));
  std::vector<VisitOutcome> outcomes;
  std::vector<Visitor> visitors = std::getenv("SIM_HELD") ? held_visitors() : reduced_held_visitors();
  if (const char* v = std::getenv("SIM_VOICE")) std::erase_if(visitors, [&](const Visitor& x) { return x.voice != v; });
  auto score = run_visits(**recognizer, **canceller, destinations, visitors, targets, sim_config(), &outcomes);
  ASSERT_TRUE(score.ok()) << score.error().message;
  for (const VisitOutcome& o : outcomes) {
    if (o.right() && o.turns <= 2 && !std::getenv("SIM_VERBOSE")) continue;
    std::printf("visit to %s: explained %d after %d turns%s\n", destinations[std::size_t(o.target)].id.c_str(),
                o.explained, o.turns, o.wrong() ? " WRONG" : "");
    for (const std::string& line : o.log) std::printf("  %s\n", line.c_str());
  }
  std::printf(
      "visits %d: right within 2 turns %.1f %%, wrong %d, mean turns %.2f, time to destination %.1f s, "
      "latency p50/p95/max %.0f/%.0f/%.0f ms, recognizer RTF %.3f, canceller %.3f of a core\n",
      score->visits, 100 * score->success_within_2(), score->wrong, score->mean_turns(), score->mean_seconds(),
      score->latency_percentile_ms(0.5), score->latency_percentile_ms(0.95), score->latency_percentile_ms(1.0),
      score->recognizer_cpu_s / score->audio_s, score->canceller_cpu_s / score->audio_s);
  EXPECT_EQ(score->wrong, 0) << "a destination explained without the visitor's yes";
  EXPECT_GE(score->success_within_2(), 0.85);
}

}  // namespace
}  // namespace kiosk::speech::sim
