// Reading checked values out of a parsed TOML document (toml++) with errors that name the
// file, the line and the full key: "board.toml:14: depth.fx_px: must be > 0". Every config
// reader (board.toml, scenarios, dataset.toml, map.toml) goes through this, so they all fail
// the same readable way and all refuse keys they do not know.
//
// Two ways to read, on one reader (they share the first error and the keys asked for):
//  - by dotted path from the root, with defaults and ranges (board.toml):
//
//   TomlReader r(table, "board.toml");
//   double fps = r.number("loop.fps", 30.0, {1, 240});
//   r.refuse_unread_keys();               // a key nobody asked for: a typo, or a stale setting
//   if (!r.ok()) return r.error();        // the first problem found
//  - key by key in a table the caller walks (scenarios, datasets, maps: arrays of tables):
//       if (!r.only_keys(t, "press.", {"at_s", "line"}) || !r.number_in(t, "press.", "at_s", at, true)) ...
//    each returns false once an error is recorded.
#pragma once

#include <toml++/toml.h>

#include <cstdint>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_set>
#include <vector>

#include "core/result.hpp"

namespace kiosk::config {

struct Range {
  double min = -1e300;
  double max = 1e300;
};

class TomlReader {
 public:
  TomlReader(const toml::table& root, std::string source_name) : root_(&root), source_(std::move(source_name)) {}

  // Values by dotted path ("display.width_px"); `fallback` when the key is absent; a value of
  // the wrong type or outside `range` is an error (remembered; the fallback is returned).
  double number(std::string_view path, double fallback, Range range = {});
  double required_number(std::string_view path, Range range = {});
  std::string string(std::string_view path, std::string fallback, const std::vector<std::string>& allowed = {});
  bool boolean(std::string_view path, bool fallback);
  // A fixed-length array of numbers ([x, y, z]); `fallback` when absent.
  std::vector<double> numbers(std::string_view path, std::vector<double> fallback, std::size_t count);
  // An array of strings (["a.pub", "b.pub"]), empty when absent.
  std::vector<std::string> strings(std::string_view path);
  // The tables of an array of tables ([[input.line]]), empty when absent.
  std::vector<const toml::table*> tables(std::string_view path);

  // A reader for a sub-table (an element of an array of tables), reporting as "prefix.key";
  // check its ok() too.
  TomlReader nested(const toml::table& table, std::string prefix) const;

  // After every setting was read: the first key of the document that neither this reader nor
  // a nested one asked for becomes the error ("board.toml:7: display.widht_px: unknown key").
  // Without it a misspelt setting would silently keep its default.
  void refuse_unread_keys();

  void fail(const toml::node* where, std::string_view path, std::string_view what);
  // fail() at a node, returning false (for the key-by-key readers' chains).
  bool refuse(const toml::node& at, std::string_view key, std::string_view what);

  // Key by key in `t` (errors name prefix + key, e.g. "press.at_s"). An absent optional key
  // leaves `out` as it was; a missing required one, a wrong type or a non-finite number is an
  // error. Each returns whether the reader is still ok.
  bool number_in(const toml::table& t, std::string_view prefix, const char* key, double& out, bool required);
  bool integer_in(const toml::table& t, std::string_view prefix, const char* key, std::int64_t& out, bool required);
  bool boolean_in(const toml::table& t, std::string_view prefix, const char* key, bool& out, bool required);
  bool string_in(const toml::table& t, std::string_view prefix, const char* key, std::string& out, bool required);
  // Refuses any key of `t` not in `allowed` (a typo would otherwise be silently ignored).
  bool only_keys(const toml::table& t, std::string_view prefix, std::initializer_list<std::string_view> allowed);
  // The array of tables at `key` of `t` ([[press]]), null when absent or not one (an error).
  const toml::array* table_array_in(const toml::table& t, std::string_view prefix, const char* key);
  bool ok() const { return !error_; }
  Error error() const { return error_ ? *error_ : Error{}; }
  const std::string& source() const { return source_; }

 private:
  const toml::node* find(std::string_view path) const;
  // The value at `key` of `t` (noted as asked for), or null; a missing required key is an error.
  const toml::node* present(const toml::table& t, std::string_view prefix, const char* key, bool required);
  std::string full_key(std::string_view path) const;
  void refuse_unread_in(const toml::table& table, const std::string& path);

  const toml::table* root_;
  // The values asked for, by this reader and its nested ones (shared with them).
  std::shared_ptr<std::unordered_set<const toml::node*>> asked_ =
      std::make_shared<std::unordered_set<const toml::node*>>();
  std::string source_;
  std::string prefix_;
  std::optional<Error> error_;
};

// Parses `text`; a syntax error names source:line:column.
Result<toml::table> parse_toml(std::string_view text, const std::string& source_name);

}  // namespace kiosk::config
