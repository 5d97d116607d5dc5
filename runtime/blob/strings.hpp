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

// nullopt when `offset` is outside the table or the string has no terminating NUL inside it.
std::optional<std::string_view> string_at(std::span<const char> table, std::uint32_t offset);

}  // namespace kiosk::blob
