// The empty room as the depth camera sees it, per pixel: the mean of the first frames' valid
// readings, then slowly pulled toward the reading wherever nobody is (faster where the reading
// is farther: something that stood there left). A pixel is foreground when its reading is
// nearer than the background by more than the noise allows. All memory is allocated by
// create(); the per-frame calls allocate nothing.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "tracking/tracker_settings.hpp"

namespace kiosk::tracking {

class BackgroundModel {
 public:
  // cap_mm: per pixel, readings at or beyond it are never foreground (they are floor: below
  // min_foreground_height_m); 0 means never foreground.
  void allocate(std::span<const std::uint16_t> cap_mm, const TrackerSettings& settings);
  bool ready() const { return learned_frames_ >= learn_frames_; }

  // During learning: accumulates a frame.
  void learn(std::span<const std::uint16_t> depth_mm);
  // After learning: the nearest reading that is still background at pixel i (readings below
  // it are foreground); the cap where the background is unknown (never a valid reading).
  std::uint16_t foreground_below_mm(std::size_t i) const { return limit_mm_[i]; }
  // Pulls the background toward the reading wherever mask[i] != person (nobody there). One
  // row in kUpdateRowStride is updated per call, in turn, each by the stride's share.
  static constexpr int kUpdateRowStride = 4;
  void update(int width_px, std::span<const std::uint16_t> depth_mm, std::span<const std::uint8_t> mask,
              std::uint8_t person);

 private:
  void set_background(std::size_t i, float mm);

  std::vector<float> background_mm_;  // 0: unknown
  std::vector<std::uint16_t> limit_mm_;
  std::vector<std::uint16_t> cap_mm_;
  std::vector<std::uint32_t> learn_sum_mm_;
  std::vector<std::uint16_t> learn_count_;
  int learn_frames_ = 0;
  int learned_frames_ = 0;
  int update_phase_ = 0;
  float update_share_ = 0, reveal_share_ = 0, min_mm_ = 0, per_m2_mm_ = 0;
};

}  // namespace kiosk::tracking
