#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <thread>

#include <nlohmann/json.hpp>

#include "map/map_view.hpp"
#include "speech/destination_speech.hpp"
#include "firmware/workers/speech_worker.hpp"
#include "test_set.hpp"

namespace kiosk::speech {
namespace {

using firmware::SpeechEvent;
using firmware::SpeechWorker;

const std::string kMap = std::string(KIOSK_BUILD_DIR) + "/data/map.blob";
const std::string kSetDir = std::string(KIOSK_BUILD_DIR) + "/speech_test_set";
const std::string kListen = std::string(KIOSK_BIN_DIR) + "/listen";

// The reduced set (held, opener, contraction), made once per build folder (200 recordings).
const std::string& manifest() {
  static const std::string path = [] {
    auto m =
        ensure_test_set(std::string(KIOSK_SOURCE_DIR) + "/tools/speech/make_test_set.sh", kListen, kMap, kSetDir, true);
    EXPECT_TRUE(m) << m.error().message;
    return m ? *m : kSetDir + "/manifest.tsv";
  }();
  return path;
}

std::string run(const std::string& cmd) {
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return out;
  char buf[4096];
  while (std::size_t n = fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  pclose(p);
  return out;
}

const TestItem& first_in_grammar(const std::vector<TestItem>& items) {
  for (const TestItem& t : items)
    if (t.in_grammar()) return t;
  return items.front();
}

struct Fixture {
  map::MapFile map;
  std::vector<DestinationSpeech> destinations;
  std::unique_ptr<Recognizer> recognizer;
};

Fixture make_fixture() {
  auto map = map::MapFile::open(kMap);
  EXPECT_TRUE(map) << map.error().message;
  auto dests = destination_speech(map->view());
  auto r = Recognizer::create(RecognizerConfig{}, dests);
  EXPECT_TRUE(r) << r.error().message;
  return {std::move(*map), std::move(dests), std::move(*r)};
}

TEST(SpeechRecognition, HeldOutVoicesClearTheFloors) {
  auto items = read_manifest(manifest(), "held");
  ASSERT_TRUE(items) << items.error().message;
  Fixture f = make_fixture();
  auto outcomes = run_items(*f.recognizer, f.destinations, *items);
  ASSERT_TRUE(outcomes) << outcomes.error().message;
  const Score s = score(*outcomes);
  std::printf("accuracy %.3f (%d/%d), rejection %.3f (%d/%d), RTF %.4f, latency p50 %.0f ms\n", s.accuracy(),
              s.in_correct, s.in_total, s.rejection(), s.oog_rejected, s.oog_total, s.rtf(),
              s.latency_percentile_ms(0.5));
  EXPECT_GE(s.in_total, 80);
  EXPECT_GE(s.oog_total, 20);
  EXPECT_GE(s.accuracy(), 0.87);  // target 0.97; this reduced set gives 0.909 (80/88; made repeatable, sox -R)
  EXPECT_GE(s.rejection(), 0.6);  // target 0.80; this reduced set gives 0.750 (18/24)
  EXPECT_LE(s.rtf(), 0.15);       // target 0.05 (CPU time; loose for shared CI machines)
}

// Requests as people say them: opened politely ("excuse me, where is the library") and in
// contracted carriers ("I'd like to go to the gym"). Each floor sits under what this reduced set
// gives and over what it gave before the grammar had openers and contractions (the opener's
// phones, or "I'd", went to the garbage loop and the request was rejected as mostly garbage).
TEST(SpeechRecognition, RequestsAsPeopleSayThemAreHeard) {
  struct Split {
    const char* name;
    double floor;  // this reduced set: now / before
  };
  for (const Split& split : {Split{"opener", 0.75},          // 0.886 (39/44) / 0.500
                             Split{"contraction", 0.72}}) {  // 0.841 (37/44) / 0.636
    auto items = read_manifest(manifest(), split.name);
    ASSERT_TRUE(items) << items.error().message;
    Fixture f = make_fixture();
    auto outcomes = run_items(*f.recognizer, f.destinations, *items);
    ASSERT_TRUE(outcomes) << outcomes.error().message;
    const Score s = score(*outcomes);
    std::printf("%s: accuracy %.3f (%d/%d)\n", split.name, s.accuracy(), s.in_correct, s.in_total);
    EXPECT_GE(s.in_total, 40) << split.name;
    EXPECT_GE(s.accuracy(), split.floor) << split.name;
  }
}

TEST(SpeechRecognition, ListenJsonSaysWhatTheBoxWouldSelect) {
  auto items = read_manifest(manifest(), "held");
  ASSERT_TRUE(items);
  const TestItem& first = items->front();
  ASSERT_TRUE(first.in_grammar());
  const auto j = nlohmann::json::parse(run(kListen + " --map " + kMap + " " + first.path + " --json"));
  for (const char* key : {"destination", "text", "confidence", "rtf"}) EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_TRUE(j["destination"].is_null() || j["destination"].is_string());
  EXPECT_TRUE(j["text"].is_string());
  EXPECT_GT(j["rtf"].get<double>(), 0.0);
}

// listen --device: a recording played into ALSA's capture side (the "file" plugin reading it
// raw over the "null" PCM, from an .asoundrc in a scratch HOME) is heard the way the box's
// microphone would be, through the real libasound.
TEST(SpeechRecognition, ListenHearsALiveAlsaMicrophone) {
  auto items = read_manifest(manifest(), "held");
  ASSERT_TRUE(items);
  const TestItem& item = first_in_grammar(*items);
  const std::string home = kSetDir + "/alsa-home", raw = home + "/request.raw";
  std::filesystem::create_directories(home);
  ASSERT_EQ(
      std::system(("sox " + item.path + " -t raw -r 16000 -c 1 -b 16 -e signed-integer " + raw + " pad 0 1.5").c_str()),
      0);
  std::ofstream(home + "/.asoundrc") << "pcm.kiosk_test {\n  type file\n  slave.pcm \"null\"\n  file \"/dev/null\"\n"
                                     << "  infile \"" << raw << "\"\n  format \"raw\"\n}\n";
  const std::string out = run("HOME=" + home + " " + kListen + " --map " + kMap +
                              " --device kiosk_test --channels 1 --seconds 3 --json 2>&1");
  if (out.find("snd_pcm_open") != std::string::npos) GTEST_SKIP() << "no ALSA null/file plugin here: " << out;
  const auto line = out.find("{\"destination\"");
  ASSERT_NE(line, std::string::npos) << out;
  const auto j = nlohmann::json::parse(out.substr(line, out.find('\n', line) - line));
  EXPECT_EQ(j["destination"], item.expected) << out;
}

TEST(SpeechRecognition, ListenNamesAMicrophoneThatIsNotThere) {
  const std::string out = run(kListen + " --map " + kMap + " --device hw:CARD=NoSuchCard --seconds 1 2>&1");
  EXPECT_NE(out.find("listen: hw:CARD=NoSuchCard: snd_pcm_open (capture)"), std::string::npos) << out;
}

TEST(SpeechRecognition, ListenRefusesAWrongRateNamingTheFile) {
  const std::string path = kSetDir + "/rate_8k.wav";
  auto items = read_manifest(manifest(), "held");
  ASSERT_TRUE(items);
  ASSERT_EQ(std::system(("sox " + items->front().path + " -r 8000 " + path).c_str()), 0);
  const std::string out = run(kListen + " --map " + kMap + " " + path + " 2>&1");
  EXPECT_NE(out.find(path + ": 8000 Hz"), std::string::npos) << out;
}

// A source that plays one recording as fast as it is read, then a quiet noise floor.
class RecordingSource : public hal::AudioSource {
 public:
  explicit RecordingSource(std::vector<std::int16_t> samples) : samples_(std::move(samples)) {}
  Result<std::size_t> read(std::int64_t, std::int64_t, std::span<std::int16_t> out, std::int64_t* first_ns) override {
    *first_ns = std::int64_t(at_) * 62'500;
    for (std::int16_t& s : out) s = at_ < samples_.size() ? samples_[at_] : std::int16_t(noise_(rng_)), ++at_;
    std::this_thread::sleep_for(std::chrono::microseconds(500));
    return out.size();
  }

 private:
  std::vector<std::int16_t> samples_;
  std::size_t at_ = 0;
  std::mt19937 rng_{7};
  std::uniform_int_distribution<int> noise_{-100, 100};
};

class StepClock : public hal::Clock {
 public:
  std::int64_t now_ns() const override { return t_.fetch_add(1'000'000); }
  void sleep_until_ns(std::int64_t) override {}
  bool simulated() const override { return true; }

 private:
  mutable std::atomic<std::int64_t> t_{0};
};

std::optional<SpeechEvent> wait_for(SpeechWorker& w, SpeechEvent::Kind kind, std::chrono::seconds limit) {
  const auto end = std::chrono::steady_clock::now() + limit;
  while (std::chrono::steady_clock::now() < end) {
    while (auto e = w.poll())
      if (e->kind == kind) return e;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return std::nullopt;
}

TEST(SpeechWorker, PresenceGatedListeningHandsTheDestinationToTheTickThread) {
  auto items = read_manifest(manifest(), "held");
  ASSERT_TRUE(items);
  const TestItem& item = first_in_grammar(*items);
  auto samples = load_mono_16k(item.path);
  ASSERT_TRUE(samples);
  Fixture f = make_fixture();
  RecordingSource source(*samples);
  StepClock clock;
  SpeechWorker worker(std::move(f.recognizer), source, clock);
  worker.set_always_listening(true);
  worker.set_presence(true);
  ASSERT_TRUE(worker.start());
  auto heard = wait_for(worker, SpeechEvent::Kind::heard, std::chrono::seconds(30));
  worker.stop();
  ASSERT_TRUE(heard) << item.text;
  EXPECT_EQ(f.destinations[std::size_t(heard->destination)].id, item.expected) << heard->text;
  EXPECT_GT(std::strlen(heard->text), 0u);
}

TEST(SpeechWorker, NothingIsHeardWhileNotListening) {
  auto items = read_manifest(manifest(), "held");
  ASSERT_TRUE(items);
  auto samples = load_mono_16k(first_in_grammar(*items).path);
  ASSERT_TRUE(samples);
  Fixture f = make_fixture();
  RecordingSource source(*samples);
  StepClock clock;
  SpeechWorker worker(std::move(f.recognizer), source, clock);
  worker.set_always_listening(true);  // but nobody is present, and the button is up
  ASSERT_TRUE(worker.start());
  std::this_thread::sleep_for(std::chrono::seconds(2));
  worker.stop();
  EXPECT_FALSE(worker.poll().has_value());
  EXPECT_FALSE(worker.listening());
}

}  // namespace
}  // namespace kiosk::speech
