// The lookups a tick makes on a hand-made utterance, and the mouth curves: openness
// interpolates between keys and is 0 outside the audio; word_at and spoken_prefix at word
// boundaries; phonemes open and close the mouth as the table says; the envelope fallback opens
// on loud audio and stays shut on silence.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "voice/mouth_curve.hpp"
#include "voice/utterance.hpp"

namespace kiosk::voice {
namespace {

Utterance two_words() {
  Utterance u;
  u.text = "Turn left.";
  u.rate_hz = 100;
  u.samples.assign(100, 0);  // 1 s
  u.words = {{0.1, 0.4, 0, 4}, {0.5, 0.9, 5, 4}};
  for (int i = 0; i <= 100; ++i) u.mouth.push_back({i * kMouthStep_s, i <= 50 ? i / 50.0f : 0.0f});
  return u;
}

TEST(Utterance, MouthOpennessInterpolatesAndIsZeroOutsideTheAudio) {
  const Utterance u = two_words();
  EXPECT_EQ(mouth_openness(u, -0.01), 0.0f);
  EXPECT_NEAR(mouth_openness(u, 0.25), 0.5f, 1e-5f);
  EXPECT_NEAR(mouth_openness(u, 0.255), 0.51f, 1e-5f);
  EXPECT_EQ(mouth_openness(u, 1.01), 0.0f);
  EXPECT_EQ(mouth_openness(Utterance{}, 0.5), 0.0f);
}

TEST(Utterance, WordAtAndSpokenPrefixAtWordBoundaries) {
  const Utterance u = two_words();
  EXPECT_EQ(word_at(u, 0.05), -1);
  EXPECT_EQ(word_at(u, 0.1), 0);
  EXPECT_EQ(word_at(u, 0.49), 0);
  EXPECT_EQ(word_at(u, 0.5), 1);
  EXPECT_EQ(spoken_prefix(u, 0.05), "");
  EXPECT_EQ(spoken_prefix(u, 0.2), "Turn");
  EXPECT_EQ(spoken_prefix(u, 0.6), "Turn left.");  // the last word brings the full stop
}

TEST(MouthCurve, VowelsOpenBilabialsAndPausesClose) {
  EXPECT_EQ(phoneme_openness("aI"), 1.0f);
  EXPECT_GT(phoneme_openness("O@"), phoneme_openness("i:"));
  EXPECT_GT(phoneme_openness("i:"), phoneme_openness("t"));
  EXPECT_EQ(phoneme_openness("m"), 0.0f);
  EXPECT_EQ(phoneme_openness("b"), 0.0f);
  EXPECT_EQ(phoneme_openness("p"), 0.0f);
  EXPECT_EQ(phoneme_openness("_:"), 0.0f);
  EXPECT_LT(phoneme_openness("f"), phoneme_openness("s"));
}

TEST(MouthCurve, PhonemesGiveASmoothCurveThatFollowsThem) {
  // "_ m a: m _": closed, open for 200 ms, closed.
  std::vector<PhonemeStart> p(5);
  const char* names[] = {"_", "m", "A:", "m", "_"};
  const double starts[] = {0.0, 0.1, 0.2, 0.4, 0.5};
  for (int i = 0; i < 5; ++i) {
    p[i].start_s = starts[i];
    std::snprintf(p[i].name, sizeof p[i].name, "%s", names[i]);
  }
  std::vector<MouthKey> keys;
  mouth_from_phonemes(p, 0.7, keys);
  ASSERT_EQ(keys.size(), 71u);
  EXPECT_NEAR(keys[30].openness, 1.0f, 0.1f);  // mid-vowel
  EXPECT_LT(keys[12].openness, 0.2f);          // on the first m
  EXPECT_LT(keys[65].openness, 0.05f);         // after it
  for (std::size_t i = 1; i < keys.size(); ++i) {
    EXPECT_NEAR(keys[i].t_s, i * kMouthStep_s, 1e-9);
    EXPECT_LT(std::abs(keys[i].openness - keys[i - 1].openness), 0.35f) << i;  // no jumps
  }
}

TEST(MouthCurve, EnvelopeOpensOnLoudAudioAndStaysShutOnSilence) {
  const int rate = 16000;
  std::vector<std::int16_t> s(rate, 0);  // 1 s: silence, a 300 ms tone, silence
  for (int i = rate * 3 / 10; i < rate * 6 / 10; ++i)
    s[i] = static_cast<std::int16_t>(8000 * std::sin(2 * std::numbers::pi * 200 * i / rate));
  std::vector<MouthKey> keys;
  mouth_from_envelope(s, rate, keys);
  ASSERT_EQ(keys.size(), 101u);
  EXPECT_LT(keys[10].openness, 0.01f);
  EXPECT_GT(keys[45].openness, 0.7f);
  EXPECT_LT(keys[90].openness, 0.01f);
}

}  // namespace
}  // namespace kiosk::voice
