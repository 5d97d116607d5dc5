// Where a pixel's 11-bit codes sit in the raw frame (§3.2), and the 11-bit companding. Shared
// by the decoder and the forward-model encoder so both use one definition of the layout.
#pragma once

#include <array>
#include <cstdint>

#include "hal/kinect2/protocol.hpp"

namespace kiosk::hal::kinect2 {

// Stored row of output row y (0 = top): the two half-images are interleaved from the centre.
constexpr int stored_row(int y) { return y < kHeight / 2 ? y + kHeight / 2 : kHeight - 1 - y; }
// Packed slot of pixel column x within a row; its code starts at bit 11 * slot of the row.
constexpr int packed_slot(int x) { return (x >> 2) + ((x & 3) << 7); }

// Sub-image of frequency k (0: 80 MHz, 1: 16 MHz, 2: 120 MHz), phase step j (0, 120, 240 deg).
constexpr int sub_image_of(int frequency, int step) { return 3 * frequency + step; }

inline constexpr std::uint16_t kSaturatedCode = 1024;  // "negative zero"
inline constexpr float kSaturatedValue = 32767.0f;
inline constexpr int kMaxMagnitude = 16320;

// Magnitude of code c (0..1023): increments of 1 below 256, then 2, 4, ... 64 per 128 codes.
constexpr int companded_magnitude(int c) {
  if (c <= 256) return c;
  int value = 256;
  int step = 2;
  int code = 256;
  while (c - code > 128) {
    value += 128 * step;
    code += 128;
    step *= 2;
  }
  return value + (c - code) * step;
}

// The 2048-entry table: signed value of every 11-bit code; kSaturatedValue for code 1024.
std::array<float, 2048> make_code_table();

}  // namespace kiosk::hal::kinect2
