#include "hal/kinect2/pixel_layout.hpp"

namespace kiosk::hal::kinect2 {

std::array<float, 2048> make_code_table() {
  std::array<float, 2048> table{};
  for (int code = 0; code < 2048; ++code) {
    const int magnitude = companded_magnitude(code & 1023);
    table[static_cast<std::size_t>(code)] = static_cast<float>((code & 1024) ? -magnitude : magnitude);
  }
  table[kSaturatedCode] = kSaturatedValue;
  return table;
}

}  // namespace kiosk::hal::kinect2
