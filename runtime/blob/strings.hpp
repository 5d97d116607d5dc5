// A string table section: NUL-terminated UTF-8 strings back to back, referred to by byte offset.
// Tools build one with StringTableBuilder; the runtime reads with string_at(), which checks that
// the offset is inside the table and the string ends inside it.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace kiosk::blob {

class StringTableBuilder {
 public:
  // Offset of `text` in the table; equal strings share one copy.
  std::uint32_t add(std::string_view text);
  const std::vector<char>& bytes() const { return bytes_; }

 private:
  std::vector<char> bytes_;
  std::unordered_map<std::string, std::uint32_t> offsets_;
};

// nullopt when `offset` is outside the table, the string has no terminating NUL inside it, or
// the offset points into the middle of a UTF-8 sequence.
std::optional<std::string_view> string_at(std::span<const char> table, std::uint32_t offset);

// The offset of the first byte that is not well-formed UTF-8 (overlong forms, surrogates and
// code points over U+10FFFF included), or nullopt when all of `text` is. Readers check a whole
// table once at open: with that and string_at()'s boundary check, every string handed out is UTF-8
// (names go into JSON reports and onto the wall, where a bad byte is an error or garbage).
std::optional<std::size_t> first_invalid_utf8(std::span<const char> text);

}  // namespace kiosk::blob
