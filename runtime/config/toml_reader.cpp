#include "config/toml_reader.hpp"

#include <cmath>
#include <sstream>

namespace kiosk::config {
namespace {

std::string format_number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string range_text(Range r) {
  if (r.min > -1e300 && r.max < 1e300) return "between " + format_number(r.min) + " and " + format_number(r.max);
  if (r.min > -1e300) return ">= " + format_number(r.min);
  return "<= " + format_number(r.max);
}

}  // namespace

// toml++ is built with exceptions here (Debian's default): they stop at this function.
Result<toml::table> parse_toml(std::string_view text, const std::string& source_name) {
  try {
    return toml::parse(text, source_name);
  } catch (const toml::parse_error& e) {
    return make_error(source_name + ":" + std::to_string(e.source().begin.line) + ":" +
                      std::to_string(e.source().begin.column) + ": " + std::string(e.description()));
  }
}

const toml::node* TomlReader::find(std::string_view path) const {
  const toml::node* n = root_->at_path(path).node();
  if (n) asked_->insert(n);
  return n;
}

void TomlReader::refuse_unread_keys() { refuse_unread_in(*root_, ""); }

// Tables and arrays of tables are walked into; every other value must have been asked for.
void TomlReader::refuse_unread_in(const toml::table& table, const std::string& path) {
  for (const auto& [key, value] : table) {
    if (!ok()) return;
    std::string at = path.empty() ? std::string(key.str()) : path + "." + std::string(key.str());
    if (const toml::table* sub = value.as_table()) {
      refuse_unread_in(*sub, at);
    } else if (const toml::array* a = value.as_array(); a && !a->empty() && a->is_array_of_tables()) {
      for (std::size_t i = 0; i < a->size(); ++i)
        refuse_unread_in(*a->get(i)->as_table(), at + "[" + std::to_string(i) + "]");
    } else if (!asked_->count(&value)) {
      fail(&value, at, "unknown key (no such setting here: a typo?)");
    }
  }
}

std::string TomlReader::full_key(std::string_view path) const {
  return prefix_.empty() ? std::string(path) : prefix_ + "." + std::string(path);
}

void TomlReader::fail(const toml::node* where, std::string_view path, std::string_view what) {
  if (error_) return;  // keep the first problem
  std::string line = where && where->source().begin.line ? std::to_string(where->source().begin.line) : "?";
  error_ = make_error(source_ + ":" + line + ": " + full_key(path) + ": " + std::string(what));
}

double TomlReader::number(std::string_view path, double fallback, Range range) {
  const toml::node* n = find(path);
  if (!n) return fallback;
  std::optional<double> v = n->value<double>();  // integers convert too
  if (!v || !n->is_number()) {
    fail(n, path, "must be a number");
    return fallback;
  }
  if (!std::isfinite(*v) || *v < range.min || *v > range.max) {
    fail(n, path, "must be " + range_text(range) + " (is " + format_number(*v) + ")");
    return fallback;
  }
  return *v;
}

double TomlReader::required_number(std::string_view path, Range range) {
  if (!find(path)) {
    fail(root_, path, "missing (a number is required)");
    return range.min > -1e300 ? range.min : 0.0;
  }
  return number(path, 0.0, range);
}

std::string TomlReader::string(std::string_view path, std::string fallback, const std::vector<std::string>& allowed) {
  const toml::node* n = find(path);
  if (!n) return fallback;
  if (!n->is_string()) {
    fail(n, path, "must be a string");
    return fallback;
  }
  std::string v = *n->value<std::string>();
  if (allowed.empty()) return v;
  for (const std::string& a : allowed)
    if (a == v) return v;
  std::string list;
  for (const std::string& a : allowed) list += (list.empty() ? "\"" : ", \"") + a + "\"";
  fail(n, path, "is \"" + v + "\"; expected one of " + list);
  return fallback;
}

bool TomlReader::boolean(std::string_view path, bool fallback) {
  const toml::node* n = find(path);
  if (!n) return fallback;
  if (!n->is_boolean()) {
    fail(n, path, "must be true or false");
    return fallback;
  }
  return *n->value<bool>();
}

std::vector<double> TomlReader::numbers(std::string_view path, std::vector<double> fallback, std::size_t count) {
  const toml::node* n = find(path);
  if (!n) return fallback;
  const toml::array* a = n->as_array();
  if (!a || a->size() != count) {
    fail(n, path, "must be an array of " + std::to_string(count) + " numbers");
    return fallback;
  }
  std::vector<double> out;
  for (const toml::node& e : *a) {
    std::optional<double> v = e.value<double>();
    if (!e.is_number() || !v || !std::isfinite(*v)) {
      fail(&e, path, "must be an array of " + std::to_string(count) + " numbers");
      return fallback;
    }
    out.push_back(*v);
  }
  return out;
}

std::vector<std::string> TomlReader::strings(std::string_view path) {
  std::vector<std::string> out;
  const toml::node* n = find(path);
  if (!n) return out;
  const toml::array* a = n->as_array();
  if (!a) {
    fail(n, path, "must be an array of strings");
    return out;
  }
  for (const toml::node& e : *a) {
    if (!e.is_string()) {
      fail(&e, path, "must be an array of strings");
      return {};
    }
    out.push_back(*e.value<std::string>());
  }
  return out;
}

std::vector<const toml::table*> TomlReader::tables(std::string_view path) {
  std::vector<const toml::table*> out;
  const toml::node* n = find(path);
  if (!n) return out;
  const toml::array* a = n->as_array();
  if (!a) {
    fail(n, path, "must be an array of tables ([[" + full_key(path) + "]])");
    return out;
  }
  for (const toml::node& e : *a) {
    if (!e.is_table()) {
      fail(&e, path, "must be an array of tables ([[" + full_key(path) + "]])");
      return {};
    }
    out.push_back(e.as_table());
  }
  return out;
}

bool TomlReader::refuse(const toml::node& at, std::string_view key, std::string_view what) {
  fail(&at, key, what);
  return false;
}

namespace {

std::string key_in(std::string_view prefix, std::string_view key) { return std::string(prefix) + std::string(key); }

}  // namespace

const toml::node* TomlReader::present(const toml::table& t, std::string_view prefix, const char* key, bool required) {
  const toml::node* n = t.get(key);
  if (n) asked_->insert(n);
  else if (required) refuse(t, key_in(prefix, key), "missing");
  return n;
}

bool TomlReader::number_in(const toml::table& t, std::string_view prefix, const char* key, double& out, bool required) {
  const toml::node* n = present(t, prefix, key, required);
  if (!n) return ok();
  if (!n->is_number()) return refuse(*n, key_in(prefix, key), "must be a number");
  const double v = n->value<double>().value_or(NAN);
  if (!std::isfinite(v)) return refuse(*n, key_in(prefix, key), "must be a finite number");
  out = v;
  return ok();
}

bool TomlReader::integer_in(const toml::table& t, std::string_view prefix, const char* key, std::int64_t& out,
                            bool required) {
  const toml::node* n = present(t, prefix, key, required);
  if (!n) return ok();
  if (!n->is_integer()) return refuse(*n, key_in(prefix, key), "must be an integer");
  out = n->as_integer()->get();
  return ok();
}

bool TomlReader::boolean_in(const toml::table& t, std::string_view prefix, const char* key, bool& out, bool required) {
  const toml::node* n = present(t, prefix, key, required);
  if (!n) return ok();
  if (!n->is_boolean()) return refuse(*n, key_in(prefix, key), "must be true or false");
  out = n->as_boolean()->get();
  return ok();
}

bool TomlReader::string_in(const toml::table& t, std::string_view prefix, const char* key, std::string& out,
                           bool required) {
  const toml::node* n = present(t, prefix, key, required);
  if (!n) return ok();
  if (!n->is_string()) return refuse(*n, key_in(prefix, key), "must be a string");
  out = n->as_string()->get();
  return ok();
}

bool TomlReader::only_keys(const toml::table& t, std::string_view prefix,
                           std::initializer_list<std::string_view> allowed) {
  for (const auto& [k, v] : t) {
    bool known = false;
    for (std::string_view a : allowed) known = known || k.str() == a;
    if (!known) return refuse(v, key_in(prefix, k.str()), "unknown key (no such setting here: a typo?)");
  }
  return ok();
}

const toml::array* TomlReader::table_array_in(const toml::table& t, std::string_view prefix, const char* key) {
  const toml::node* n = t.get(key);
  if (!n) return nullptr;
  const toml::array* a = n->as_array();
  if (!a || !a->is_array_of_tables()) {
    refuse(*n, key_in(prefix, key), "must be an array of tables ([[" + key_in(prefix, key) + "]])");
    return nullptr;
  }
  return a;
}

TomlReader TomlReader::nested(const toml::table& table, std::string prefix) const {
  TomlReader r(table, source_);
  r.prefix_ = prefix_.empty() ? std::move(prefix) : prefix_ + "." + prefix;
  r.asked_ = asked_;
  return r;
}

}  // namespace kiosk::config
