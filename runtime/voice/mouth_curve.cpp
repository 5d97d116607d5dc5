#include "voice/mouth_curve.hpp"

#include <algorithm>
#include <cmath>

namespace kiosk::voice {
namespace {

// By the first letter of an espeak-ng English vowel name: a A (open) ... i I u U (close).
float vowel_openness(char first) {
  switch (first) {
    case 'a':
    case 'A':
      return 1.0f;
    case 'O':
    case '0':
    case 'V':
      return 0.8f;
    case 'E':
    case '3':
      return 0.7f;
    case 'e':
    case 'o':
      return 0.65f;
    case '@':
      return 0.5f;
    default:
      return 0.45f;  // i I u U
  }
}

bool is_vowel(char first) { return std::string_view("aAeEiIoOuUV03@").find(first) != std::string_view::npos; }

float consonant_openness(std::string_view name) {
  switch (name[0]) {
    case 'm':
    case 'b':
    case 'p':
      return 0.0f;  // lips closed
    case 'f':
    case 'v':
      return 0.1f;  // lower lip on the teeth
    case 'w':
      return 0.15f;  // rounded
    case 's':
    case 'z':
    case 'S':
    case 'Z':
    case 't':
    case 'd':
    case 'T':
    case 'D':
      return 0.2f;
    case 'n':
    case 'l':
    case 'r':
    case 'k':
    case 'g':
    case 'N':
    case 'h':
    case 'j':
      return 0.3f;
    default:
      return 0.25f;
  }
}

// Zero-phase one-pole smoothing of a series sampled every kMouthStep_s.
void smooth(std::vector<MouthKey>& keys) {
  const float a = static_cast<float>(1.0 - std::exp2(-kMouthStep_s / kMouthHalflife_s));
  for (std::size_t i = 1; i < keys.size(); ++i)
    keys[i].openness = keys[i - 1].openness + a * (keys[i].openness - keys[i - 1].openness);
  for (std::size_t i = keys.size(); i-- > 1;)
    keys[i - 1].openness = keys[i].openness + a * (keys[i - 1].openness - keys[i].openness);
}

void resize_keys(double duration_s, std::vector<MouthKey>& out) {
  const auto n = static_cast<std::size_t>(std::ceil(std::max(0.0, duration_s) / kMouthStep_s)) + 1;
  out.resize(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = {static_cast<double>(i) * kMouthStep_s, 0.0f};
}

}  // namespace

float phoneme_openness(std::string_view name) {
  if (name.empty() || name[0] == '_') return 0.0f;  // pause
  return is_vowel(name[0]) ? vowel_openness(name[0]) : consonant_openness(name);
}

void mouth_from_phonemes(std::span<const PhonemeStart> phonemes, double duration_s, std::vector<MouthKey>& out) {
  resize_keys(duration_s, out);
  std::size_t p = 0;
  float target = 0.0f;
  for (MouthKey& key : out) {
    while (p < phonemes.size() && phonemes[p].start_s <= key.t_s) target = phoneme_openness(phonemes[p++].name);
    key.openness = target;
  }
  if (!out.empty()) out.front().openness = out.back().openness = 0.0f;
  smooth(out);
}

void mouth_from_envelope(std::span<const std::int16_t> samples, int rate_hz, std::vector<MouthKey>& out) {
  const double duration_s = rate_hz > 0 ? double(samples.size()) / rate_hz : 0.0;
  resize_keys(duration_s, out);
  if (samples.empty()) return;
  const auto half_window = static_cast<std::size_t>(0.01 * rate_hz);  // 20 ms windows
  std::vector<float> rms(out.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    const auto centre = static_cast<std::size_t>(out[i].t_s * rate_hz);
    const std::size_t lo = centre > half_window ? centre - half_window : 0;
    const std::size_t hi = std::min(samples.size(), centre + half_window);
    double sum = 0;
    for (std::size_t s = lo; s < hi; ++s) sum += double(samples[s]) * samples[s];
    rms[i] = hi > lo ? static_cast<float>(std::sqrt(sum / double(hi - lo))) : 0.0f;
  }
  // The loud syllables (the 95th percentile of the windows) open to 0.9.
  std::vector<float> sorted = rms;
  std::sort(sorted.begin(), sorted.end());
  const float loud = std::max(sorted[sorted.size() * 95 / 100], 1.0f);
  for (std::size_t i = 0; i < out.size(); ++i) out[i].openness = std::min(1.0f, 0.9f * rms[i] / loud);
  out.front().openness = out.back().openness = 0.0f;
  smooth(out);
}

}  // namespace kiosk::voice
