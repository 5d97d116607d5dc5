#include "tracking/background_model.hpp"

#include <algorithm>

namespace kiosk::tracking {

void BackgroundModel::allocate(std::size_t pixel_count, const TrackerSettings& s) {
  background_mm_.assign(pixel_count, 0.0f);
  limit_mm_.assign(pixel_count, 65535);
  learn_sum_mm_.assign(pixel_count, 0);
  learn_count_.assign(pixel_count, 0);
  learn_frames_ = s.background_learn_frames;
  learned_frames_ = 0;
  update_share_ = s.background_update_share;
  reveal_share_ = s.background_reveal_share;
  min_mm_ = s.foreground_min_mm;
  per_m2_mm_ = s.foreground_per_m2_mm;
}

void BackgroundModel::set_background(std::size_t i, float mm) {
  background_mm_[i] = mm;
  const float depth_m = mm * 0.001f;
  const float margin_mm = min_mm_ + per_m2_mm_ * depth_m * depth_m;
  limit_mm_[i] = static_cast<std::uint16_t>(std::clamp(mm - margin_mm, 0.0f, 65535.0f));
}

void BackgroundModel::learn(std::span<const std::uint16_t> depth_mm) {
  for (std::size_t i = 0; i < depth_mm.size(); ++i) {
    if (depth_mm[i] == 0) continue;
    learn_sum_mm_[i] += depth_mm[i];
    ++learn_count_[i];
  }
  if (++learned_frames_ < learn_frames_) return;
  for (std::size_t i = 0; i < depth_mm.size(); ++i)
    if (learn_count_[i] > 0) set_background(i, static_cast<float>(learn_sum_mm_[i]) / learn_count_[i]);
}

void BackgroundModel::update(std::span<const std::uint16_t> depth_mm, std::span<const std::uint8_t> mask,
                             std::uint8_t person) {
  for (std::size_t i = 0; i < depth_mm.size(); ++i) {
    const auto d = static_cast<float>(depth_mm[i]);
    if (d == 0 || mask[i] == person) continue;
    const float bg = background_mm_[i];
    if (bg == 0) {
      set_background(i, d);
      continue;
    }
    const float share = d > bg + (bg - static_cast<float>(limit_mm_[i])) ? reveal_share_ : update_share_;
    set_background(i, bg + share * (d - bg));
  }
}

}  // namespace kiosk::tracking
