// The one parser of outside bytes in hal/v4l2: a captured 16-bit depth buffer (Z16, or another
// little-endian 16-bit format such as Y16) as the driver filled it, rows `bytes_per_line`
// apart, into the tracker's millimetres. Checks every size against the buffer first, so a
// short or odd buffer is an error, never a read past its end. No allocation.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/result.hpp"

namespace kiosk::hal::v4l2 {

struct DepthLayout {
  int width_px = 0;
  int height_px = 0;
  std::uint32_t bytes_per_line = 0;  // >= 2 * width_px (drivers may pad rows)
  float depth_units_mm = 1.0f;       // millimetres per count (RealSense D4xx: 1; D405: 0.1)
};

// Why a buffer was refused; `ok` when it was converted.
enum class BufferProblem { ok, bad_layout, short_buffer, bad_output };

const char* describe(BufferProblem p);

// Converts `bytes` (what the driver says it used) into `out_mm` (width * height values):
// raw count * depth_units_mm, rounded, saturated at 65535 mm; 0 (no reading) stays 0. At 1 mm
// per count rows are copied; other units go through a table of all 65536 counts made once
// (128 KiB, at construction: nothing is allocated per frame).
class DepthConverter {
 public:
  explicit DepthConverter(const DepthLayout& layout);
  const DepthLayout& layout() const { return layout_; }
  BufferProblem convert(std::span<const std::uint8_t> bytes, std::span<std::uint16_t> out_mm) const;

 private:
  DepthLayout layout_;
  std::vector<std::uint16_t> mm_of_count_;  // empty at 1 mm per count
};

// One-off conversion (tests, tools): builds the converter each call.
BufferProblem convert_depth(std::span<const std::uint8_t> bytes, const DepthLayout& layout,
                            std::span<std::uint16_t> out_mm);

}  // namespace kiosk::hal::v4l2
