#include "speech/playback_activity.hpp"

#include <algorithm>

namespace kiosk::speech {

PlaybackActivity::PlaybackActivity(PlaybackActivityConfig config)
    : config_(config),
      frame_of_slot_(std::size_t(std::max(1, config.history_frames)), -1),
      audible_(frame_of_slot_.size(), false) {
  config_.frame_samples = std::max(1, config_.frame_samples);
  config_.frame_ns = std::max<std::int64_t>(1, config_.frame_ns);
}

void PlaybackActivity::note(std::span<const std::int16_t> reference, std::int64_t first_sample_ns) {
  const std::int64_t sample_ns = config_.frame_ns / config_.frame_samples;
  for (std::size_t at = 0; at < reference.size(); at += std::size_t(config_.frame_samples)) {
    const auto frame = reference.subspan(at, std::min(reference.size() - at, std::size_t(config_.frame_samples)));
    double energy = 0;
    for (std::int16_t s : frame) energy += double(s) * s;
    const std::int64_t index = (first_sample_ns + std::int64_t(at) * sample_ns) / config_.frame_ns;
    if (index < 0) continue;
    const std::size_t slot = std::size_t(index % std::int64_t(frame_of_slot_.size()));
    frame_of_slot_[slot] = index;
    audible_[slot] = energy > config_.audible_rms * config_.audible_rms * double(frame.size());
  }
}

float PlaybackActivity::share(std::int64_t start_ns, std::int64_t end_ns) const {
  const std::int64_t first = std::max<std::int64_t>(0, start_ns / config_.frame_ns);
  const std::int64_t last = end_ns / config_.frame_ns;  // exclusive
  if (last <= first) return 0.0f;
  int audible = 0;
  for (std::int64_t f = first; f < last; ++f) {
    const std::size_t slot = std::size_t(f % std::int64_t(frame_of_slot_.size()));
    audible += frame_of_slot_[slot] == f && audible_[slot];
  }
  return float(audible) / float(last - first);
}

void PlaybackActivity::clear() {
  std::fill(frame_of_slot_.begin(), frame_of_slot_.end(), -1);
  std::fill(audible_.begin(), audible_.end(), false);
}

}  // namespace kiosk::speech
