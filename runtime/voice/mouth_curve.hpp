// The mouth-openness curve of an utterance, sampled every kMouthStep_s from t = 0 to the end.
// From phoneme events (preferred): each phoneme holds a target opening from its start to the
// next phoneme's (open vowels 1, close vowels 0.45, most consonants 0.2-0.3, labiodentals f/v
// 0.1, bilabials m/b/p and pauses 0), smoothed forward and backward by a one-pole filter of
// kMouthHalflife_s so the lips move ahead of the sound a little and never jump. From the audio
// envelope (fallback, for a voice that reports no phonemes): RMS over 20 ms windows, scaled so
// that the loud syllables reach ~0.9, then the same smoothing.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "voice/utterance.hpp"

namespace kiosk::voice {

inline constexpr double kMouthHalflife_s = 0.02;

// A phoneme as espeak-ng names it ("aI", "m", "_:"), starting at start_s.
struct PhonemeStart {
  double start_s = 0;
  char name[9] = {};
};

// Target opening of one espeak-ng phoneme (its ASCII name), 0..1.
float phoneme_openness(std::string_view espeak_name);

// Overwrite `out` with the curve for an utterance of duration_s.
void mouth_from_phonemes(std::span<const PhonemeStart> phonemes, double duration_s, std::vector<MouthKey>& out);
void mouth_from_envelope(std::span<const std::int16_t> samples, int rate_hz, std::vector<MouthKey>& out);

}  // namespace kiosk::voice
