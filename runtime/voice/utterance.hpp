// An utterance: one sentence of the guide's voice, synthesised ahead of time (VoiceSynth), as
// plain data: mono 16-bit PCM, when each word starts and ends, and how open the mouth is over
// time. The lookups a tick makes (mouth_openness, spoken_prefix, word_at) are O(log words) or
// O(1), allocate nothing and take time from the utterance's first sample.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace kiosk::voice {

// One spoken word, located in the shown text (Utterance::text).
struct WordTiming {
  double start_s = 0;                   // from the first sample
  double end_s = 0;                     // the next pause or the next word, whichever is first
  std::uint32_t text_offset_bytes = 0;  // UTF-8 byte range of the word in Utterance::text
  std::uint32_t text_length_bytes = 0;
};

// Mouth openness 0 (closed) .. 1 (wide open) at t_s; keys are kMouthStep_s apart from t = 0.
struct MouthKey {
  double t_s = 0;
  float openness = 0;
};
inline constexpr double kMouthStep_s = 0.01;

enum class MouthSource : std::uint8_t {
  kPhonemes,  // espeak-ng phoneme events: vowels open, m/b/p closed (the normal case)
  kEnvelope,  // RMS of the audio over 20 ms windows (a voice that reports no phonemes)
};

struct Utterance {
  std::string text;                   // the subtitle text, as shown (what was spoken may
                                      // differ: "60 m" is said "60 metres")
  std::vector<std::int16_t> samples;  // mono
  int rate_hz = 0;                    // espeak-ng's rate, 22050 Hz
  std::vector<WordTiming> words;      // in spoken order, start_s increasing
  std::vector<MouthKey> mouth;        // evenly spaced, kMouthStep_s apart, from t = 0
  MouthSource mouth_source = MouthSource::kPhonemes;

  double duration_s() const { return rate_hz > 0 ? double(samples.size()) / rate_hz : 0.0; }
};

// 0 before the start and after the end; linear between keys. No allocation.
float mouth_openness(const Utterance& u, double t_s);

// Index of the last word that has started by t_s, or -1 before the first. No allocation.
int word_at(const Utterance& u, double t_s);

// The part of u.text spoken by t_s, for revealing or highlighting the subtitle word by word:
// empty before the first word; a word is revealed when it starts, with what follows it up to
// the next word (spaces, punctuation); the whole text once the last word has started. Grows
// monotonically with t_s. A view into u.text; no allocation.
std::string_view spoken_prefix(const Utterance& u, double t_s);

}  // namespace kiosk::voice
