#include "blob/strings.hpp"

#include <cstring>

namespace kiosk::blob {

std::uint32_t StringTableBuilder::add(std::string_view text) {
  std::string key(text);
  if (auto it = offsets_.find(key); it != offsets_.end()) return it->second;
  auto offset = static_cast<std::uint32_t>(bytes_.size());
  bytes_.insert(bytes_.end(), text.begin(), text.end());
  bytes_.push_back('\0');
  offsets_.emplace(std::move(key), offset);
  return offset;
}

std::optional<std::string_view> string_at(std::span<const char> table, std::uint32_t offset) {
  if (offset >= table.size()) return std::nullopt;
  const char* start = table.data() + offset;
  if ((static_cast<unsigned char>(*start) & 0xC0) == 0x80) return std::nullopt;  // a continuation byte
  const void* end = std::memchr(start, '\0', table.size() - offset);
  if (end == nullptr) return std::nullopt;
  return std::string_view(start, static_cast<const char*>(end) - start);
}

namespace {

// The length of the well-formed UTF-8 sequence at text[i], or 0 (RFC 3629, Table 3-7 of Unicode).
std::size_t utf8_sequence(std::span<const char> text, std::size_t i) {
  auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char b0 = byte(i);
  if (b0 < 0x80) return 1;
  std::size_t n = 0;
  unsigned char lo = 0x80, hi = 0xBF;  // allowed range of the second byte
  if (b0 >= 0xC2 && b0 <= 0xDF) n = 2;
  else if (b0 >= 0xE0 && b0 <= 0xEF) n = 3, lo = b0 == 0xE0 ? 0xA0 : 0x80, hi = b0 == 0xED ? 0x9F : 0xBF;
  else if (b0 >= 0xF0 && b0 <= 0xF4) n = 4, lo = b0 == 0xF0 ? 0x90 : 0x80, hi = b0 == 0xF4 ? 0x8F : 0xBF;
  else return 0;
  if (i + n > text.size()) return 0;
  if (byte(i + 1) < lo || byte(i + 1) > hi) return 0;
  for (std::size_t k = 2; k < n; ++k)
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
  return n;
}

}  // namespace

std::optional<std::size_t> first_invalid_utf8(std::span<const char> text) {
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t n = utf8_sequence(text, i);
    if (n == 0) return i;
    i += n;
  }
  return std::nullopt;
}

}  // namespace kiosk::blob
