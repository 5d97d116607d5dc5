#include "core/number_text.hpp"

#include <charconv>
#include <cmath>
#include <sstream>
#include <string>
#include <system_error>

namespace kiosk {
namespace {

Error number_error(std::string_view what, std::string_view text, std::string_view why) {
  return make_error(std::string(what) + ": '" + std::string(text) + "' " + std::string(why));
}

template <class T>
std::string range_text(T value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

template <class T>
Result<T> parse_whole(std::string_view what, std::string_view text, T min, T max, std::string_view kind) {
  T value{};
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec == std::errc::result_out_of_range)
    return number_error(what, text, "is out of range " + range_text(min) + ".." + range_text(max));
  if (text.empty() || ec != std::errc{} || ptr != end) return number_error(what, text, kind);
  if (value < min) return number_error(what, text, "is below " + range_text(min));
  if (value > max) return number_error(what, text, "is above " + range_text(max));
  return value;
}

}  // namespace

Result<std::int64_t> parse_integer(std::string_view what, std::string_view text, std::int64_t min, std::int64_t max) {
  return parse_whole<std::int64_t>(what, text, min, max, "is not a whole number");
}

Result<std::uint64_t> parse_unsigned(std::string_view what, std::string_view text, std::uint64_t max) {
  return parse_whole<std::uint64_t>(what, text, 0, max, "is not a whole number of 0 or more");
}

Result<double> parse_real(std::string_view what, std::string_view text, double min, double max) {
  auto value = parse_whole<double>(what, text, min, max, "is not a number");
  if (value && !std::isfinite(*value)) return number_error(what, text, "is not a finite number");
  return value;
}

Status parse_into(std::string_view what, std::string_view text, int& out, int min, int max) {
  auto value = parse_integer(what, text, min, max);
  if (!value) return value.error();
  out = static_cast<int>(*value);
  return {};
}

Status parse_into(std::string_view what, std::string_view text, double& out, double min, double max) {
  auto value = parse_real(what, text, min, max);
  if (!value) return value.error();
  out = *value;
  return {};
}

}  // namespace kiosk
