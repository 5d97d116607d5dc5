#include "hal/audio_alsa/mixdown.hpp"

#include <algorithm>

namespace kiosk::hal {

namespace {

std::int16_t clamp16(std::int64_t v) { return std::int16_t(std::clamp<std::int64_t>(v, -32768, 32767)); }

}  // namespace

void mix_mean(std::span<const std::int16_t> in, int channels, std::span<std::int16_t> out) {
  const std::size_t ch = std::size_t(channels);
  for (std::size_t i = 0; i < out.size(); ++i) {
    std::int64_t sum = 0;
    for (std::size_t c = 0; c < ch; ++c) sum += in[i * ch + c];
    out[i] = clamp16(sum / channels);
  }
}

void mix_mean(std::span<const std::int32_t> in, int channels, std::span<std::int16_t> out) {
  const std::size_t ch = std::size_t(channels);
  for (std::size_t i = 0; i < out.size(); ++i) {
    std::int64_t sum = 0;
    for (std::size_t c = 0; c < ch; ++c) sum += in[i * ch + c];
    out[i] = clamp16((sum / channels) >> 16);
  }
}

void mix_delay_and_sum(std::span<const std::int16_t> in, int channels, std::span<const int> delay_samples,
                       std::span<std::int16_t> out) {
  const std::size_t ch = std::size_t(channels);
  for (std::size_t i = 0; i < out.size(); ++i) {
    std::int64_t sum = 0;
    for (std::size_t c = 0; c < ch; ++c) {
      const std::int64_t from = std::int64_t(i) - (c < delay_samples.size() ? delay_samples[c] : 0);
      if (from >= 0 && std::size_t(from) < out.size()) sum += in[std::size_t(from) * ch + c];
    }
    out[i] = clamp16(sum / channels);
  }
}

}  // namespace kiosk::hal
