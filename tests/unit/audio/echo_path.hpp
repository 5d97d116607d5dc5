// A synthetic echo path for testing the echo canceller without a room: the guide's "voice"
// (noise shaped like speech: a low-pass spectrum, syllable-rate bursts), the speaker-to-
// microphone path (a delay and a decaying random impulse response, like a small room), and
// the echo-return-loss enhancement (ERLE) the canceller achieves on it.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>
#include <span>
#include <vector>

namespace kiosk::audio::testing {

// Speech-like noise: white noise through a one-pole low-pass, gated at syllable rate (4 Hz).
inline std::vector<std::int16_t> speech_like(std::size_t samples, std::uint32_t seed, double peak = 8000) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> white(0.0, 1.0);
  std::vector<std::int16_t> out(samples);
  double low = 0;
  for (std::size_t i = 0; i < samples; ++i) {
    low = 0.85 * low + 0.15 * white(rng);
    const double syllable = 0.55 + 0.45 * std::sin(2 * M_PI * 4.0 * double(i) / 16000.0 + seed);
    out[i] = std::int16_t(std::clamp(low * peak * syllable, -32000.0, 32000.0));
  }
  return out;
}

struct EchoPath;
inline double speaker(double sample, const EchoPath& path);

struct EchoPath {
  std::int32_t delay_samples = 480;  // 30 ms at 16 kHz
  std::int32_t taps = 800;           // 50 ms of reverberation
  double gain = 0.6;                 // the loudest tap; a speaker close to the microphone
  double noise = 30;                 // the microphone's own noise floor (rms, in samples)
  bool speaker_saturates = true;     // a small speaker's soft clipping (not linear: limits ERLE)
  std::uint32_t seed = 7;
};

inline double speaker(double sample, const EchoPath& path) {
  if (!path.speaker_saturates) return sample;
  return 20000.0 * std::tanh(sample / 20000.0);
}

// The microphone's copy of `played` through `path`, with its noise floor (no near-end voice).
inline std::vector<double> echo_of(std::span<const std::int16_t> played, const EchoPath& path) {
  std::mt19937 rng(path.seed);
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<double> h(std::size_t(path.taps));
  for (std::size_t k = 0; k < h.size(); ++k)
    h[k] = path.gain * std::exp(-double(k) / 120.0) * (k == 0 ? 1.0 : 0.4 * n(rng));
  std::vector<double> echo(played.size(), 0.0);
  for (std::size_t i = 0; i < played.size(); ++i) {
    double acc = 0;
    for (std::size_t k = 0; k < h.size(); ++k) {
      const std::ptrdiff_t j = std::ptrdiff_t(i) - path.delay_samples - std::ptrdiff_t(k);
      if (j >= 0) acc += h[k] * speaker(played[std::size_t(j)], path);
    }
    echo[i] = acc + path.noise * n(rng);
  }
  return echo;
}

inline double energy(std::span<const double> x, std::size_t from) {
  double e = 0;
  for (std::size_t i = from; i < x.size(); ++i) e += x[i] * x[i];
  return e;
}

inline double energy(std::span<const std::int16_t> x, std::size_t from) {
  double e = 0;
  for (std::size_t i = from; i < x.size(); ++i) e += double(x[i]) * x[i];
  return e;
}

inline std::vector<std::int16_t> to_pcm(std::span<const double> x) {
  std::vector<std::int16_t> out(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) out[i] = std::int16_t(std::clamp(std::lround(x[i]), -32768L, 32767L));
  return out;
}

}  // namespace kiosk::audio::testing
