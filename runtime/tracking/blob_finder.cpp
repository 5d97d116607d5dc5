#include "tracking/blob_finder.hpp"

#include <algorithm>
#include <cstdlib>

namespace kiosk::tracking {

void BlobFinder::allocate(int width_px, int height_px, int max_blobs) {
  width_ = width_px;
  const auto n = static_cast<std::size_t>(width_px) * static_cast<std::size_t>(height_px);
  label_.assign(n, -1);
  parent_.assign(n, 0);
  count_.assign(n, 0);
  slot_.assign(n, -1);
  pixels_.assign(n, 0);
  blobs_.assign(static_cast<std::size_t>(max_blobs), Blob{});
}

std::int32_t BlobFinder::find_root(std::int32_t label) {
  while (parent_[static_cast<std::size_t>(label)] != label) {
    auto& p = parent_[static_cast<std::size_t>(label)];
    p = parent_[static_cast<std::size_t>(p)];  // path halving
    label = p;
  }
  return label;
}

void BlobFinder::join(std::int32_t a, std::int32_t b) {
  a = find_root(a);
  b = find_root(b);
  if (a != b) parent_[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
}

std::int32_t BlobFinder::label_pixel(std::size_t i, std::span<const std::uint16_t> depth_mm, int jump_mm) {
  const auto w = static_cast<std::size_t>(width_);
  const int d = depth_mm[i];
  const bool has_left = i % w != 0 && label_[i - 1] >= 0 && std::abs(depth_mm[i - 1] - d) < jump_mm;
  const bool has_up = i >= w && label_[i - w] >= 0 && std::abs(depth_mm[i - w] - d) < jump_mm;
  if (has_left && has_up) {
    join(label_[i - 1], label_[i - w]);
    return label_[i - 1];
  }
  if (has_left) return label_[i - 1];
  if (has_up) return label_[i - w];
  parent_[static_cast<std::size_t>(label_count_)] = label_count_;
  return label_count_++;
}

void BlobFinder::collect_blobs(int min_pixels) {
  blob_count_ = 0;
  for (std::int32_t l = 0; l < label_count_; ++l) {
    slot_[static_cast<std::size_t>(l)] = -1;
    if (parent_[static_cast<std::size_t>(l)] != l || count_[static_cast<std::size_t>(l)] < min_pixels) continue;
    const Blob b{l, count_[static_cast<std::size_t>(l)]};
    if (blob_count_ < blobs_.size()) {
      blobs_[blob_count_++] = b;
    } else if (blobs_.back().pixel_count < b.pixel_count) {
      blobs_.back() = b;
    } else {
      continue;
    }
    std::sort(blobs_.begin(), blobs_.begin() + static_cast<std::ptrdiff_t>(blob_count_),
              [](const Blob& x, const Blob& y) { return x.pixel_count > y.pixel_count; });
  }
  for (std::size_t k = 0; k < blob_count_; ++k)
    slot_[static_cast<std::size_t>(blobs_[k].root)] = static_cast<std::int32_t>(k);
}

std::span<const Blob> BlobFinder::find(std::span<const std::uint8_t> foreground,
                                       std::span<const std::uint16_t> depth_mm, int jump_mm, int min_pixels) {
  label_count_ = 0;
  pixel_count_ = 0;
  for (std::size_t i = 0; i < foreground.size(); ++i) {
    if (foreground[i] == 0) {
      label_[i] = -1;
      continue;
    }
    label_[i] = label_pixel(i, depth_mm, jump_mm);
    pixels_[pixel_count_++] = static_cast<std::int32_t>(i);
  }
  std::fill(count_.begin(), count_.begin() + label_count_, 0);
  for (std::size_t k = 0; k < pixel_count_; ++k) {
    const auto i = static_cast<std::size_t>(pixels_[k]);
    label_[i] = find_root(label_[i]);
    ++count_[static_cast<std::size_t>(label_[i])];
  }
  collect_blobs(min_pixels);
  return {blobs_.data(), blob_count_};
}

int BlobFinder::blob_of(std::size_t pixel) const {
  const std::int32_t root = label_[pixel];
  return root < 0 ? -1 : slot_[static_cast<std::size_t>(root)];
}

}  // namespace kiosk::tracking
