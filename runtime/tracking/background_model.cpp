#include "tracking/background_model.hpp"

#include <algorithm>

namespace kiosk::tracking {

void BackgroundModel::allocate(std::span<const std::uint16_t> cap_mm, const TrackerSettings& s) {
  const std::size_t pixel_count = cap_mm.size();
  background_mm_.assign(pixel_count, 0.0f);
  cap_mm_.assign(cap_mm.begin(), cap_mm.end());
  limit_mm_ = cap_mm_;
  learn_sum_mm_.assign(pixel_count, 0);
  learn_count_.assign(pixel_count, 0);
  learn_frames_ = s.background_learn_frames;
  learned_frames_ = 0;
  update_share_ = std::min(1.0f, s.background_update_share * kUpdateRowStride);
  reveal_share_ = std::min(1.0f, s.background_reveal_share * kUpdateRowStride);
  min_mm_ = s.foreground_min_mm;
  per_m2_mm_ = s.foreground_per_m2_mm;
}

void BackgroundModel::set_background(std::size_t i, float mm) {
  background_mm_[i] = mm;
  const float depth_m = mm * 0.001f;
  const float margin_mm = min_mm_ + per_m2_mm_ * depth_m * depth_m;
  const auto limit = static_cast<std::uint16_t>(std::clamp(mm - margin_mm, 0.0f, 65535.0f));
  limit_mm_[i] = std::min(limit, cap_mm_[i]);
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

void BackgroundModel::update(int width_px, std::span<const std::uint16_t> depth_mm, std::span<const std::uint8_t> mask,
                             std::uint8_t person) {
  const auto width = static_cast<std::size_t>(width_px);
  const std::size_t rows = depth_mm.size() / width;
  for (auto v = static_cast<std::size_t>(update_phase_); v < rows; v += kUpdateRowStride) {
    for (std::size_t i = v * width; i < (v + 1) * width; ++i) {
      const auto d = static_cast<float>(depth_mm[i]);
      if (d == 0 || mask[i] == person) continue;
      const float bg = background_mm_[i];
      if (bg == 0) {
        set_background(i, d);
        continue;
      }
      const bool revealed = d > 2 * bg - static_cast<float>(limit_mm_[i]);  // farther by the margin
      set_background(i, bg + (revealed ? reveal_share_ : update_share_) * (d - bg));
    }
  }
  update_phase_ = (update_phase_ + 1) % kUpdateRowStride;
}

}  // namespace kiosk::tracking
