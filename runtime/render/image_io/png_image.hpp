// RGBA8 images as PNG files (libpng), and the comparison the golden-image tests use. Offline
// and test code only: the appliance never writes PNGs.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/result.hpp"

namespace kiosk::render {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // row 0 = top
};

Result<Image> read_png(const std::string& path);
Status write_png(const std::string& path, const Image& image);

struct ImageDifference {
  int differing_pixels = 0;  // pixels where some channel differs by more than the tolerance
  int max_channel_delta = 0;
  Image visual;              // differing pixels in red over a dimmed copy of `expected`
};

// Compares two same-sized images channel by channel.
Result<ImageDifference> compare_images(const Image& expected, const Image& actual,
                                       int channel_tolerance);

}  // namespace kiosk::render
