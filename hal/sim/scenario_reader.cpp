#include "hal/sim/scenario_reader.hpp"

#include <cmath>

namespace kiosk::hal::sim {
namespace {

std::string full_key(std::string_view prefix, std::string_view key) {
  return std::string(prefix) + std::string(key);
}

}  // namespace

int line_of(const toml::node& n) { return static_cast<int>(n.source().begin.line); }

bool TomlReader::fail(const toml::node& at, std::string_view key, std::string_view what) {
  if (error_.empty()) error_ = file_ + ":" + std::to_string(line_of(at)) + ": " + std::string(key) + ": " + std::string(what);
  return false;
}

bool TomlReader::number(const toml::table& t, std::string_view prefix, const char* key, double& out, bool required) {
  const toml::node* n = t.get(key);
  if (!n) return required ? fail(t, full_key(prefix, key), "missing") : true;
  if (!n->is_floating_point() && !n->is_integer()) return fail(*n, full_key(prefix, key), "expected a number");
  const double v = n->value<double>().value_or(NAN);
  if (!std::isfinite(v)) return fail(*n, full_key(prefix, key), "not a finite number");
  out = v;
  return true;
}

bool TomlReader::integer(const toml::table& t, std::string_view prefix, const char* key, std::int64_t& out,
                         bool required) {
  const toml::node* n = t.get(key);
  if (!n) return required ? fail(t, full_key(prefix, key), "missing") : true;
  if (!n->is_integer()) return fail(*n, full_key(prefix, key), "expected an integer");
  out = n->as_integer()->get();
  return true;
}

bool TomlReader::boolean(const toml::table& t, std::string_view prefix, const char* key, bool& out, bool required) {
  const toml::node* n = t.get(key);
  if (!n) return required ? fail(t, full_key(prefix, key), "missing") : true;
  if (!n->is_boolean()) return fail(*n, full_key(prefix, key), "expected true or false");
  out = n->as_boolean()->get();
  return true;
}

bool TomlReader::string(const toml::table& t, std::string_view prefix, const char* key, std::string& out,
                        bool required) {
  const toml::node* n = t.get(key);
  if (!n) return required ? fail(t, full_key(prefix, key), "missing") : true;
  if (!n->is_string()) return fail(*n, full_key(prefix, key), "expected a string");
  out = n->as_string()->get();
  return true;
}

bool TomlReader::only_keys(const toml::table& t, std::string_view prefix,
                           std::initializer_list<std::string_view> allowed) {
  for (const auto& [k, v] : t) {
    bool known = false;
    for (std::string_view a : allowed) known = known || k.str() == a;
    if (!known) return fail(v, full_key(prefix, k.str()), "unknown key");
  }
  return true;
}

const toml::array* TomlReader::table_array(const toml::table& root, const char* key) {
  const toml::node* n = root.get(key);
  if (!n) return nullptr;
  const toml::array* a = n->as_array();
  if (!a || !a->is_array_of_tables()) {
    fail(*n, key, std::string("expected [[") + key + "]] tables");
    return nullptr;
  }
  return a;
}

}  // namespace kiosk::hal::sim
