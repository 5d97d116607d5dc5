// Connected foreground regions of a depth image: 4-neighbours join when both are foreground and
// their depths differ by less than a jump (so a person in front of another stays apart). Two
// passes with union-find over provisional labels; every buffer is allocated once.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace kiosk::tracking {

struct Blob {
  std::int32_t root = 0;  // union-find root (internal)
  int pixel_count = 0;
};

class BlobFinder {
 public:
  void allocate(int width_px, int height_px, int max_blobs);

  // foreground[i] != 0 marks pixel i. Returns the blobs of at least min_pixels, the largest
  // first, at most max_blobs of them; blob_of(i) then gives pixel i's index in that list (-1:
  // not in one).
  std::span<const Blob> find(std::span<const std::uint8_t> foreground, std::span<const std::uint16_t> depth_mm,
                             int jump_mm, int min_pixels);
  int blob_of(std::size_t pixel) const;
  // The foreground pixels of the last find(), in scan order.
  std::span<const std::int32_t> foreground_pixels() const { return {pixels_.data(), pixel_count_}; }

 private:
  std::int32_t find_root(std::int32_t label);
  void join(std::int32_t a, std::int32_t b);
  std::int32_t label_pixel(std::size_t i, std::span<const std::uint16_t> depth_mm, int jump_mm);
  void collect_blobs(int min_pixels);

  int width_ = 0;
  std::vector<std::int32_t> label_;   // per pixel: provisional label, then root (-1: background)
  std::vector<std::int32_t> parent_;  // union-find over provisional labels
  std::vector<std::int32_t> count_;   // pixels per root
  std::vector<std::int32_t> slot_;    // blob index per root, -1 if not kept
  std::vector<std::int32_t> pixels_;  // foreground pixel indices
  std::size_t pixel_count_ = 0;
  std::int32_t label_count_ = 0;
  std::vector<Blob> blobs_;
  std::size_t blob_count_ = 0;
};

}  // namespace kiosk::tracking
