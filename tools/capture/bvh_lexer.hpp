// Internal to the BVH reader: a cursor over the text that yields whitespace-separated tokens
// ('{' and '}' always stand alone), keeps the line number for error messages, and reads the
// MOTION part line by line. Never reads past the end of the text.
#pragma once

#include <charconv>
#include <cmath>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>

#include "core/result.hpp"

namespace kiosk::capture::detail {

struct Token {
  std::string_view text;  // empty at the end of the input
  int line = 0;
};

// Parses a whole token as a double ("+" prefix allowed); nothing when it is not a number.
inline std::optional<double> parse_double(std::string_view s) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  double value = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return value;
}

class Lexer {
 public:
  Lexer(std::string_view text, const std::string& name) : text_(text), name_(name) {}

  Token next() {
    skip_space();
    const int line = line_;
    if (pos_ >= text_.size()) return {{}, line};
    const std::size_t start = pos_;
    if (text_[pos_] == '{' || text_[pos_] == '}') {
      ++pos_;
    } else {
      while (pos_ < text_.size() && !is_space(text_[pos_]) && text_[pos_] != '{' && text_[pos_] != '}') {
        ++pos_;
      }
    }
    return {text_.substr(start, pos_ - start), line};
  }

  // The rest of the current line, then moves to the start of the next one.
  Token rest_of_line() {
    const int line = line_;
    const std::size_t start = pos_;
    while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
    const std::string_view rest = text_.substr(start, pos_ - start);
    if (pos_ < text_.size()) {
      ++pos_;
      ++line_;
    }
    return {rest, line};
  }

  bool at_end() const { return pos_ >= text_.size(); }
  int line() const { return line_; }
  std::size_t remaining_bytes() const { return text_.size() - pos_; }

  Error error(int line, const std::string& what) const {
    return make_error(name_ + ":" + std::to_string(line) + ": " + what);
  }

  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }

 private:
  void skip_space() {
    while (pos_ < text_.size() && is_space(text_[pos_])) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
  }

  std::string_view text_;
  const std::string& name_;
  std::size_t pos_ = 0;
  int line_ = 1;
};

}  // namespace kiosk::capture::detail
