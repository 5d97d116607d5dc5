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
  const void* end = std::memchr(start, '\0', table.size() - offset);
  if (end == nullptr) return std::nullopt;
  return std::string_view(start, static_cast<const char*>(end) - start);
}

}  // namespace kiosk::blob
