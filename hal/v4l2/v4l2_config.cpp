#include "hal/v4l2/v4l2_config.hpp"

namespace kiosk::hal::v4l2 {

std::string fourcc_name(std::uint32_t fourcc) {
  std::string s(4, ' ');
  for (int i = 0; i < 4; ++i) {
    const char c = static_cast<char>((fourcc >> (8 * i)) & 0xff);
    if (c < 0x20 || c > 0x7e) return "";
    s[static_cast<std::size_t>(i)] = c;
  }
  return s;
}

std::uint32_t fourcc_from(const std::string& name) {
  if (name.empty() || name.size() > 4) return 0;
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    const char c = i < name.size() ? name[i] : ' ';  // "Z16" means "Z16 "
    if (c < 0x20 || c > 0x7e) return 0;
    v |= std::uint32_t(static_cast<unsigned char>(c)) << (8 * i);
  }
  return v;
}

}  // namespace kiosk::hal::v4l2
