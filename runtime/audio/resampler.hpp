// Sample-rate conversion of 16-bit mono (speexdsp's resampler): the guide's voice (espeak-ng,
// 22050 Hz) to the microphone's 16 kHz, so that it can serve as the echo canceller's reference.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "core/result.hpp"

namespace kiosk::audio {

class Resampler {
 public:
  // quality 0..10 (speexdsp's; 5 is its default for VoIP). Errors name the bad rate.
  static Result<std::unique_ptr<Resampler>> create(int in_rate_hz, int out_rate_hz, int quality = 5);
  ~Resampler();
  Resampler(const Resampler&) = delete;
  Resampler& operator=(const Resampler&) = delete;

  // Converts `in` and appends the output to `out` (about in.size() * out/in samples; the
  // filter's delay keeps a few back until the next call or flush()).
  void process(std::span<const std::int16_t> in, std::vector<std::int16_t>& out);
  // The samples still in the filter (zeros pushed through), appended to `out`.
  void flush(std::vector<std::int16_t>& out);

 private:
  Resampler() = default;
  struct Handles;
  std::unique_ptr<Handles> h_;
  int in_rate_ = 0, out_rate_ = 0;
};

// One whole sound at another rate (a fresh resampler, flushed).
Result<std::vector<std::int16_t>> resample(std::span<const std::int16_t> in, int in_rate_hz, int out_rate_hz);

}  // namespace kiosk::audio
