#include "map/destination_lookup.hpp"

namespace kiosk::map {
namespace {

bool is_separator(char c) { return c == ' ' || c == '_' || c == '-' || c == '\t'; }
char lower(char c) { return (c >= 'A' && c <= 'Z') ? char(c - 'A' + 'a') : c; }

// Strips ASCII blanks and U+3000 (E3 80 80) from both ends.
std::string_view trim(std::string_view s) {
  for (;;) {
    if (!s.empty() && is_separator(s.front())) s.remove_prefix(1);
    else if (s.starts_with("\xE3\x80\x80")) s.remove_prefix(3);
    else break;
  }
  for (;;) {
    if (!s.empty() && is_separator(s.back())) s.remove_suffix(1);
    else if (s.ends_with("\xE3\x80\x80")) s.remove_suffix(3);
    else break;
  }
  return s;
}

// Advances over one normalised character: a run of separators counts as one ' '.
char next_char(std::string_view s, std::size_t& i) {
  if (is_separator(s[i])) {
    while (i < s.size() && is_separator(s[i])) ++i;
    return ' ';
  }
  return lower(s[i++]);
}

}  // namespace

bool names_match(std::string_view a, std::string_view b) {
  a = trim(a);
  b = trim(b);
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size())
    if (next_char(a, i) != next_char(b, j)) return false;
  return i == a.size() && j == b.size();
}

std::optional<std::uint32_t> find_destination(const MapView& map, std::string_view query) {
  const auto dests = map.destinations();
  if (trim(query).empty()) return std::nullopt;
  for (std::uint32_t i = 0; i < dests.size(); ++i)
    if (names_match(map.text(dests[i].id), query)) return i;
  for (std::uint32_t i = 0; i < dests.size(); ++i)
    if (names_match(map.text(dests[i].name_en), query) || names_match(map.text(dests[i].name_ja), query)) return i;
  for (std::uint32_t i = 0; i < dests.size(); ++i)
    for (std::uint32_t a = 0; a < dests[i].alias_count; ++a)
      if (names_match(map.alias(dests[i], a), query)) return i;
  return std::nullopt;
}

}  // namespace kiosk::map
