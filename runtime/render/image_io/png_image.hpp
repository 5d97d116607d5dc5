// RGBA8 images as PNG files (libpng), and the comparison the golden-image tests use. Offline,
// test and sim code only: on a real board the appliance never writes PNGs (the sim board's
// --frames-out does, outside the ticks).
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
// 2x2 box filter (an odd last row or column is dropped).
Image halve(const Image& image);
// Reads a PNG and halves it until it is at most max_width_px wide (a poster for the screen).
Result<Image> read_png_at_most(const std::string& path, int max_width_px);

struct ImageDifference {
  int differing_pixels = 0;  // pixels where some channel differs by more than the tolerance
  int max_channel_delta = 0;
  Image visual;  // differing pixels in red over a dimmed copy of `expected`
};

// Compares two same-sized images channel by channel.
Result<ImageDifference> compare_images(const Image& expected, const Image& actual, int channel_tolerance);

}  // namespace kiosk::render
