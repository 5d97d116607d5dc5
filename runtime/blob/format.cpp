#include "blob/format.hpp"

namespace kiosk::blob {

std::string fourcc_text(std::uint32_t code) {
  std::string text(4, '?');
  for (int i = 0; i < 4; ++i) {
    char c = static_cast<char>((code >> (8 * i)) & 0xff);
    if (c >= 0x20 && c < 0x7f) text[i] = c;
  }
  return text;
}

}  // namespace kiosk::blob
