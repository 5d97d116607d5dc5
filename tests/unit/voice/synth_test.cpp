// espeak-ng through VoiceSynth: a leg's sentence becomes audible PCM at 22050 Hz whose words are
// in order inside the audio, a mouth that opens while speaking and is shut before and after, a
// spoken prefix that grows to the whole sentence; bad settings are refused; threads are safe.
#include <gtest/gtest.h>

#include <cmath>
#include <future>
#include <string>
#include <vector>

#include "voice/voice_synth.hpp"

namespace kiosk::voice {
namespace {

const std::string kSentence = "From here, go straight for about 60 m, then turn right.";
constexpr int kSentenceWords = 11;  // "m" is said "metres" and stays one word

VoiceSynth synth() {
  auto s = VoiceSynth::create();
  EXPECT_TRUE(s) << s.error().message;
  return *s;
}

Utterance say(const std::string& text) {
  auto u = synth().synthesise(text);
  EXPECT_TRUE(u) << u.error().message;
  return u ? *u : Utterance{};
}

double rms(const std::vector<std::int16_t>& samples) {
  double sum = 0;
  for (std::int16_t s : samples) sum += double(s) * s;
  return samples.empty() ? 0 : std::sqrt(sum / double(samples.size()));
}

TEST(VoiceSynth, SaysASentenceAsAudibleMonoPcmAtEspeaksRate) {
  const Utterance u = say(kSentence);
  EXPECT_EQ(u.rate_hz, 22050);
  EXPECT_EQ(u.text, kSentence);
  EXPECT_GT(u.duration_s(), 2.0);
  EXPECT_LT(u.duration_s(), 8.0);
  EXPECT_GT(rms(u.samples), 500.0);  // not silent (full scale 32767)
}

TEST(VoiceSynth, WordsAreInOrderWithinTheAudioAndNameTheShownText) {
  const Utterance u = say(kSentence);
  ASSERT_EQ(static_cast<int>(u.words.size()), kSentenceWords);
  double last_start = -1;
  std::uint32_t last_offset = 0;
  for (const WordTiming& w : u.words) {
    EXPECT_GT(w.start_s, last_start);
    EXPECT_LE(w.start_s, w.end_s);
    EXPECT_LE(w.end_s, u.duration_s());
    EXPECT_GE(w.text_offset_bytes, last_offset);
    EXPECT_LE(w.text_offset_bytes + w.text_length_bytes, u.text.size());
    last_start = w.start_s, last_offset = w.text_offset_bytes;
  }
  EXPECT_EQ(u.text.substr(u.words[0].text_offset_bytes, u.words[0].text_length_bytes), "From");
  EXPECT_EQ(u.text.substr(u.words[7].text_offset_bytes, u.words[7].text_length_bytes), "m");
  EXPECT_EQ(u.text.substr(u.words[10].text_offset_bytes, u.words[10].text_length_bytes), "right");
}

TEST(VoiceSynth, MouthIsShutBeforeAndAfterAndOpensWhileSpeaking) {
  const Utterance u = say(kSentence);
  EXPECT_EQ(u.mouth_source, MouthSource::kPhonemes);
  EXPECT_EQ(mouth_openness(u, -0.5), 0.0f);
  EXPECT_EQ(mouth_openness(u, u.duration_s() + 0.01), 0.0f);
  EXPECT_LT(mouth_openness(u, 0.0), 0.05f);
  float widest = 0;
  for (double t = 0; t < u.duration_s(); t += 0.005) {
    const float m = mouth_openness(u, t);
    EXPECT_GE(m, 0.0f);
    EXPECT_LE(m, 1.0f);
    widest = std::max(widest, m);
  }
  EXPECT_GT(widest, 0.3f);
  // Around the middle of the sentence, within a word, it opens too.
  const WordTiming& straight = u.words[3];
  float in_word = 0;
  for (double t = straight.start_s; t < straight.end_s; t += 0.005) in_word = std::max(in_word, mouth_openness(u, t));
  EXPECT_GT(in_word, 0.3f);
}

TEST(VoiceSynth, SpokenPrefixGrowsWordByWordToTheWholeText) {
  const Utterance u = say(kSentence);
  EXPECT_TRUE(spoken_prefix(u, -0.1).empty());
  std::size_t last = 0;
  int changes = 0;
  for (double t = 0; t <= u.duration_s() + 0.1; t += 0.01) {
    const std::string_view p = spoken_prefix(u, t);
    EXPECT_GE(p.size(), last);
    EXPECT_EQ(p, std::string_view(u.text).substr(0, p.size()));
    changes += p.size() != last;
    last = p.size();
  }
  EXPECT_EQ(last, u.text.size());
  EXPECT_EQ(changes, kSentenceWords);
  EXPECT_EQ(spoken_prefix(u, u.words[1].start_s), "From here,");
}

TEST(VoiceSynth, SynthesisesEveryLegsEnglishSentence) {
  std::vector<map::Leg> legs(2);
  legs[0].text_en = "From here, go straight for about 60 m, then turn right.";
  legs[0].text_ja = "まっすぐ約60メートル進み、右に曲がります。";
  legs[1].text_en = "Go straight for about 50 m, and Central Library is in front of you.";
  auto set = synth().synthesise_legs(legs);
  ASSERT_TRUE(set) << set.error().message;
  ASSERT_EQ(set->utterances.size(), 2u);
  EXPECT_EQ(set->utterances[1].text, legs[1].text_en);
  EXPECT_GT(set->utterances[1].words.size(), 10u);
  EXPECT_GT(set->synth_wall_s, 0.0);
}

TEST(VoiceSynth, RateChangesTheDuration) {
  auto slow = VoiceSynth::create({"en-us", 120, 50});
  auto fast = VoiceSynth::create({"en-us", 240, 50});
  ASSERT_TRUE(slow && fast);
  auto a = slow->synthesise(kSentence), b = fast->synthesise(kSentence);
  ASSERT_TRUE(a && b);
  EXPECT_GT(a->duration_s(), 1.5 * b->duration_s());
}

TEST(VoiceSynth, RefusesBadSettingsByName) {
  auto voice = VoiceSynth::create({"xx-nope", 160, 50});
  ASSERT_FALSE(voice);
  EXPECT_NE(voice.error().message.find("xx-nope"), std::string::npos);
  auto rate = VoiceSynth::create({"en-us", 20, 50});
  ASSERT_FALSE(rate);
  EXPECT_NE(rate.error().message.find("rate 20"), std::string::npos);
  auto pitch = VoiceSynth::create({"en-us", 160, 101});
  ASSERT_FALSE(pitch);
  EXPECT_NE(pitch.error().message.find("pitch 101"), std::string::npos);
}

TEST(VoiceSynth, ThreadsWithDifferentSettingsGetWhatTheyAskedFor) {
  // espeak-ng carries waveform state from one synthesis to the next, so samples differ a
  // little run to run; the settings show in the duration (rate) and the words.
  auto slow = VoiceSynth::create({"en-us", 120, 30});
  auto fast = VoiceSynth::create({"en-us", 240, 70});
  ASSERT_TRUE(slow && fast);
  const auto slow_alone = slow->synthesise(kSentence), fast_alone = fast->synthesise(kSentence);
  ASSERT_TRUE(slow_alone && fast_alone);
  std::vector<std::future<Result<Utterance>>> runs;
  for (int i = 0; i < 6; ++i)
    runs.push_back(std::async(std::launch::async, [&, i] { return (i % 2 ? *fast : *slow).synthesise(kSentence); }));
  for (int i = 0; i < 6; ++i) {
    auto u = runs[i].get();
    ASSERT_TRUE(u) << u.error().message;
    const Utterance& alone = i % 2 ? *fast_alone : *slow_alone;
    EXPECT_NEAR(u->duration_s(), alone.duration_s(), 0.02 * alone.duration_s()) << "run " << i;
    EXPECT_EQ(u->words.size(), alone.words.size()) << "run " << i;
  }
}

TEST(VoiceSynth, AnEmptyTextIsAnEmptyUtterance) {
  const Utterance u = say("");
  EXPECT_TRUE(u.words.empty());
  EXPECT_LT(u.duration_s(), 0.5);
  EXPECT_TRUE(spoken_prefix(u, 1.0).empty());
}

}  // namespace
}  // namespace kiosk::voice
