#include "voice/spoken_text.hpp"

#include <cctype>

namespace kiosk::voice {
namespace {

struct Unit {
  std::string_view shown;
  std::string_view singular, plural;
};
constexpr Unit kUnits[] = {{"km", "kilometre", "kilometres"}, {"m", "metre", "metres"}};

bool is_letter(char c) { return std::isalpha(static_cast<unsigned char>(c)) != 0; }
bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

// The number that ends at `end` (exclusive) in `s` is exactly "1".
bool number_is_one(std::string_view s, std::size_t end) {
  return end >= 1 && s[end - 1] == '1' && (end < 2 || !(is_digit(s[end - 2]) || s[end - 2] == '.'));
}

// A unit abbreviation at `i`, after "<digits> ", as a word of its own.
const Unit* unit_at(std::string_view s, std::size_t i) {
  if (i < 2 || s[i - 1] != ' ' || !is_digit(s[i - 2])) return nullptr;
  for (const Unit& u : kUnits) {
    const std::size_t end = i + u.shown.size();
    if (s.substr(i, u.shown.size()) == u.shown && (end == s.size() || !is_letter(s[end]))) return &u;
  }
  return nullptr;
}

}  // namespace

void make_spoken_text(std::string_view shown, SpokenText& out) {
  out.text.clear();
  out.shown_offset_bytes.clear();
  auto append = [&](std::string_view piece, std::size_t from) {
    out.text += piece;
    out.shown_offset_bytes.insert(out.shown_offset_bytes.end(), piece.size(), static_cast<std::uint32_t>(from));
  };
  for (std::size_t i = 0; i < shown.size();) {
    if (const Unit* u = unit_at(shown, i)) {
      append(number_is_one(shown, i - 1) ? u->singular : u->plural, i);
      i += u->shown.size();
    } else {
      append(shown.substr(i, 1), i);
      ++i;
    }
  }
  out.shown_offset_bytes.push_back(static_cast<std::uint32_t>(shown.size()));
}

}  // namespace kiosk::voice
