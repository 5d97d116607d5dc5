#include "update/firmware_version.hpp"

#include <algorithm>
#include <charconv>

namespace kiosk::update {

std::string FirmwareVersion::text() const {
  std::string s;
  for (std::size_t i = 0; i < parts.size(); ++i) s += (i ? "." : "") + std::to_string(parts[i]);
  return s.empty() ? "0" : s;
}

std::strong_ordering FirmwareVersion::operator<=>(const FirmwareVersion& other) const {
  const std::size_t n = std::max(parts.size(), other.parts.size());
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t a = i < parts.size() ? parts[i] : 0;
    const std::uint32_t b = i < other.parts.size() ? other.parts[i] : 0;
    if (a != b) return a <=> b;
  }
  return std::strong_ordering::equal;
}

Result<FirmwareVersion> parse_firmware_version(std::string_view text) {
  FirmwareVersion v;
  const auto bad = [&] { return make_error("firmware version \"" + std::string(text) + "\": expected N[.N[.N[.N]]]"); };
  std::size_t pos = 0;
  while (true) {
    const std::size_t end = std::min(text.find('.', pos), text.size());
    const std::string_view part = text.substr(pos, end - pos);
    std::uint32_t n = 0;
    if (part.empty() || part.size() > 9) return bad();
    auto [ptr, ec] = std::from_chars(part.data(), part.data() + part.size(), n);
    if (ec != std::errc{} || ptr != part.data() + part.size()) return bad();
    v.parts.push_back(n);
    if (v.parts.size() > 4) return bad();
    if (end == text.size()) break;
    pos = end + 1;
  }
  return v;
}

}  // namespace kiosk::update
