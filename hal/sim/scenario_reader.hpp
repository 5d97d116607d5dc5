// The checked accessors the scenario reader is made of: each reads one key of a TOML table and
// records the first error as "FILE:LINE: key: what is wrong" (LINE of the value, or of the
// table when the key is missing). Internal to hal/sim.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>
#include <toml++/toml.h>

namespace kiosk::hal::sim {

class TomlReader {
 public:
  explicit TomlReader(std::string file) : file_(std::move(file)) {}

  bool fail(const toml::node& at, std::string_view key, std::string_view what);
  bool failed() const { return !error_.empty(); }
  const std::string& error() const { return error_; }
  const std::string& file() const { return file_; }

  // Each returns false (and records the error) on a wrong type or a missing required key;
  // an absent optional key leaves `out` as it was.
  bool number(const toml::table& t, std::string_view prefix, const char* key, double& out, bool required);
  bool integer(const toml::table& t, std::string_view prefix, const char* key, std::int64_t& out, bool required);
  bool boolean(const toml::table& t, std::string_view prefix, const char* key, bool& out, bool required);
  bool string(const toml::table& t, std::string_view prefix, const char* key, std::string& out, bool required);
  // Refuses keys not in `allowed` (a typo would otherwise be silently ignored).
  bool only_keys(const toml::table& t, std::string_view prefix, std::initializer_list<std::string_view> allowed);
  // The tables of an array of tables ([[press]]); false on a wrong type.
  const toml::array* table_array(const toml::table& root, const char* key);

 private:
  std::string file_;
  std::string error_;
};

int line_of(const toml::node& n);

}  // namespace kiosk::hal::sim
