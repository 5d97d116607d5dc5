// Strict numbers from text (command-line values): the whole text is the number, in the range the
// caller gives, or an error that names what it was for, e.g. "--routes: '1e3' is not a whole
// number" or "--content-version: -1 is below 0". No sign wrap (strtoull takes "-1" as 2^64-1),
// no trailing garbage (atoi takes "1e3" as 1), no silent 0 (atoi takes "abc" as 0), no NaN/inf.
#pragma once

#include <cstdint>
#include <limits>
#include <string_view>

#include "core/result.hpp"

namespace kiosk {

Result<std::int64_t> parse_integer(std::string_view what, std::string_view text, std::int64_t min,
                                   std::int64_t max = std::numeric_limits<std::int64_t>::max());
Result<std::uint64_t> parse_unsigned(std::string_view what, std::string_view text,
                                     std::uint64_t max = std::numeric_limits<std::uint64_t>::max());
Result<double> parse_real(std::string_view what, std::string_view text, double min,
                          double max = std::numeric_limits<double>::max());

// The same into an int / double the caller holds, for option parsers that collect errors:
// `out` is only written on success.
Status parse_into(std::string_view what, std::string_view text, int& out, int min,
                  int max = std::numeric_limits<int>::max());
Status parse_into(std::string_view what, std::string_view text, double& out, double min,
                  double max = std::numeric_limits<double>::max());

}  // namespace kiosk
