#include "hal/v4l2/depth_convert.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>

namespace kiosk::hal::v4l2 {
namespace {

void copy_row_le16(const std::uint8_t* row, int width, std::uint16_t* out) {
  if constexpr (std::endian::native == std::endian::little) {
    std::memcpy(out, row, 2 * static_cast<std::size_t>(width));
  } else {
    for (int x = 0; x < width; ++x) out[x] = static_cast<std::uint16_t>(row[2 * x] | (row[2 * x + 1] << 8));
  }
}

void map_row(std::uint16_t* row, int width, const std::uint16_t* mm_of_count) {
  for (int x = 0; x < width; ++x) row[x] = mm_of_count[row[x]];
}

bool layout_ok(const DepthLayout& l) {
  if (l.width_px <= 0 || l.height_px <= 0 || l.width_px > 16384 || l.height_px > 16384) return false;
  if (l.bytes_per_line < 2 * static_cast<std::uint32_t>(l.width_px)) return false;
  return l.depth_units_mm > 0.0f && l.depth_units_mm <= 1000.0f;
}

}  // namespace

const char* describe(BufferProblem p) {
  switch (p) {
    case BufferProblem::ok:
      return "ok";
    case BufferProblem::bad_layout:
      return "bad layout (size, row pitch or depth units)";
    case BufferProblem::short_buffer:
      return "short buffer (fewer bytes than the image needs)";
    case BufferProblem::bad_output:
      return "output buffer of the wrong size";
  }
  return "?";
}

DepthConverter::DepthConverter(const DepthLayout& layout) : layout_(layout) {
  if (!layout_ok(layout) || layout.depth_units_mm == 1.0f) return;
  mm_of_count_.resize(65536);
  for (std::size_t count = 0; count < mm_of_count_.size(); ++count) {
    const double mm = std::floor(double(count) * layout.depth_units_mm + 0.5);
    mm_of_count_[count] = static_cast<std::uint16_t>(std::min(mm, 65535.0));
  }
}

BufferProblem DepthConverter::convert(std::span<const std::uint8_t> bytes, std::span<std::uint16_t> out_mm) const {
  const DepthLayout& l = layout_;
  if (!layout_ok(l)) return BufferProblem::bad_layout;
  const int w = l.width_px, h = l.height_px;
  if (out_mm.size() != static_cast<std::size_t>(w) * static_cast<std::size_t>(h)) return BufferProblem::bad_output;
  // The last row need not be padded.
  const std::size_t row_bytes = 2 * static_cast<std::size_t>(w);
  const std::size_t needed = static_cast<std::size_t>(l.bytes_per_line) * static_cast<std::size_t>(h - 1) + row_bytes;
  if (bytes.size() < needed) return BufferProblem::short_buffer;
  for (int y = 0; y < h; ++y) {
    const std::uint8_t* row = bytes.data() + static_cast<std::size_t>(y) * l.bytes_per_line;
    std::uint16_t* out = out_mm.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(w);
    copy_row_le16(row, w, out);
    if (!mm_of_count_.empty()) map_row(out, w, mm_of_count_.data());
  }
  return BufferProblem::ok;
}

BufferProblem convert_depth(std::span<const std::uint8_t> bytes, const DepthLayout& layout,
                            std::span<std::uint16_t> out_mm) {
  return DepthConverter(layout).convert(bytes, out_mm);
}

}  // namespace kiosk::hal::v4l2
