// Fuzzes the V4L2 depth buffer conversion (hal/v4l2/depth_convert): a layout taken from the
// first 8 bytes (width, height, row padding, depth units: any, including nonsense) and a buffer
// of the remaining bytes, as a driver could hand it over. Never a crash or a read past the
// buffer (ASan); what converts matches a plain per-pixel formula.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <span>
#include <vector>

#include "hal/v4l2/depth_convert.hpp"

using kiosk::hal::v4l2::BufferProblem;
using kiosk::hal::v4l2::DepthLayout;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 8) return 0;
  DepthLayout layout;
  layout.width_px = data[0] - 8;  // some negative and zero sizes too
  layout.height_px = data[1] - 8;
  float units;
  std::memcpy(&units, data + 4, sizeof units);
  layout.depth_units_mm = data[3] & 1 ? units : 1.0f;
  layout.bytes_per_line = static_cast<std::uint32_t>(std::max(0, layout.width_px) * 2 + data[2] - 4);
  const std::span<const std::uint8_t> bytes(data + 8, size - 8);
  const std::size_t pixels = static_cast<std::size_t>(std::max(0, layout.width_px) * std::max(0, layout.height_px));
  std::vector<std::uint16_t> out(pixels);
  if (convert_depth(bytes, layout, out) != BufferProblem::ok) return 0;
  for (int y = 0; y < layout.height_px; ++y)
    for (int x = 0; x < layout.width_px; ++x) {
      const std::size_t at = static_cast<std::size_t>(y) * layout.bytes_per_line + 2 * static_cast<std::size_t>(x);
      if (at + 1 >= bytes.size()) std::abort();  // converted although the pixel is not in the buffer
      const unsigned count = bytes[at] | (bytes[at + 1] << 8);
      const double mm = std::min(65535.0, std::floor(count * double(layout.depth_units_mm) + 0.5));
      const double got = out[static_cast<std::size_t>(y * layout.width_px + x)];
      if (std::abs(got - mm) > 1.0 + mm * 1e-4) std::abort();
    }
  return 0;
}
