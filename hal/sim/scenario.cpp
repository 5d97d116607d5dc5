// The scenario reader (format in README.md), on the one checked TOML reader (runtime/config).
#include "hal/sim/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/file_io.hpp"
#include "config/toml_reader.hpp"

namespace kiosk::hal::sim {
namespace {

namespace fs = std::filesystem;
using config::TomlReader;

int line_of(const toml::node& n) { return static_cast<int>(n.source().begin.line); }

constexpr std::int64_t kMaxChatter = 100;
constexpr double kMaxTimeS = 1e6;  // 11.6 days: far beyond any visit, far within int64 ns

// A time key: >= 0 and not absurdly large (it becomes int64 nanoseconds).
bool check_time(TomlReader& r, const toml::table& t, const std::string& prefix, const char* key, double value) {
  if (value < 0) return r.refuse(*t.get(key), prefix + key, "must be >= 0");
  if (value > kMaxTimeS) return r.refuse(*t.get(key), prefix + key, "must be <= 1000000");
  return true;
}

bool read_header(TomlReader& r, const toml::table& root, Scenario& s) {
  const toml::node* n = root.get("scenario");
  if (!n) return r.refuse(root, "scenario", "missing table [scenario]");
  const toml::table* t = n->as_table();
  if (!t) return r.refuse(*n, "scenario", "must be a table");
  double noise = s.noise_floor_dbfs;
  std::int64_t seed = static_cast<std::int64_t>(s.seed);
  if (!r.only_keys(*t, "scenario.", {"name", "duration_s", "noise_floor_dbfs", "seed"}) ||
      !r.string_in(*t, "scenario.", "name", s.name, true) ||
      !r.number_in(*t, "scenario.", "duration_s", s.duration_s, false) ||
      !r.number_in(*t, "scenario.", "noise_floor_dbfs", noise, false) ||
      !r.integer_in(*t, "scenario.", "seed", seed, false))
    return false;
  if (!check_time(r, *t, "scenario.", "duration_s", s.duration_s)) return false;
  if (s.duration_s <= 0) return r.refuse(*t->get("duration_s"), "scenario.duration_s", "must be > 0");
  if (noise > 0 || noise < -140)
    return r.refuse(*t->get("noise_floor_dbfs"), "scenario.noise_floor_dbfs", "must be in [-140, 0]");
  s.noise_floor_dbfs = static_cast<float>(noise);
  s.seed = static_cast<std::uint64_t>(seed);
  return true;
}

bool read_chatter(TomlReader& r, const toml::table& t, const char* what, int& chatter, double& chatter_ms) {
  const std::string prefix = std::string(what) + ".";
  std::int64_t n = chatter;
  if (!r.integer_in(t, prefix, "chatter", n, false) || !r.number_in(t, prefix, "chatter_ms", chatter_ms, false))
    return false;
  if (n < 0 || n > kMaxChatter) return r.refuse(*t.get("chatter"), prefix + "chatter", "must be in [0, 100]");
  if (chatter_ms <= 0 || chatter_ms > 1000)
    return r.refuse(*t.get("chatter_ms"), prefix + "chatter_ms", "must be in (0, 1000]");
  chatter = static_cast<int>(n);
  return true;
}

bool read_press(TomlReader& r, const toml::table& t, Scenario& s) {
  LinePress p;
  p.source_line = line_of(t);
  if (!r.only_keys(t, "press.", {"at_s", "line", "hold_s", "chatter", "chatter_ms"}) ||
      !r.number_in(t, "press.", "at_s", p.at_s, true) || !r.string_in(t, "press.", "line", p.line, true) ||
      !r.number_in(t, "press.", "hold_s", p.hold_s, false) || !read_chatter(r, t, "press", p.chatter, p.chatter_ms))
    return false;
  if (!check_time(r, t, "press.", "at_s", p.at_s) || !check_time(r, t, "press.", "hold_s", p.hold_s)) return false;
  if (p.hold_s <= 0) return r.refuse(*t.get("hold_s"), "press.hold_s", "must be > 0");
  if (2.0 * p.chatter * p.chatter_ms >= p.hold_s * 1000.0)
    return r.refuse(*t.get("chatter"), "press.chatter", "the bounces (2 x chatter x chatter_ms) outlast hold_s");
  s.presses.push_back(std::move(p));
  return true;
}

bool read_level(TomlReader& r, const toml::table& t, Scenario& s) {
  LineLevel l;
  l.source_line = line_of(t);
  if (!r.only_keys(t, "level.", {"at_s", "line", "active", "chatter", "chatter_ms"}) ||
      !r.number_in(t, "level.", "at_s", l.at_s, true) || !r.string_in(t, "level.", "line", l.line, true) ||
      !r.boolean_in(t, "level.", "active", l.active, false) || !read_chatter(r, t, "level", l.chatter, l.chatter_ms))
    return false;
  if (!check_time(r, t, "level.", "at_s", l.at_s)) return false;
  s.levels.push_back(std::move(l));
  return true;
}

bool read_path_key(TomlReader& r, const toml::node& n, Person& p) {
  const toml::table* t = n.as_table();
  if (!t) return r.refuse(n, "person.path", "must be tables { at_s, x, z }");
  PathKey k;
  double x = 0, z = 0;
  if (!r.only_keys(*t, "person.path.", {"at_s", "x", "z"}) || !r.number_in(*t, "person.path.", "at_s", k.at_s, true) ||
      !r.number_in(*t, "person.path.", "x", x, true) || !r.number_in(*t, "person.path.", "z", z, true))
    return false;
  if (!check_time(r, *t, "person.path.", "at_s", k.at_s)) return false;
  if (std::abs(x) > 1000) return r.refuse(*t->get("x"), "person.path.x", "must be within 1000 m of the origin");
  if (std::abs(z) > 1000) return r.refuse(*t->get("z"), "person.path.z", "must be within 1000 m of the origin");
  if (!p.path.empty() && k.at_s <= p.path.back().at_s) {
    std::ostringstream os;
    os << "keys must be sorted: " << k.at_s << " is not after " << p.path.back().at_s;
    return r.refuse(*t->get("at_s"), "person.path.at_s", os.str());
  }
  k.floor_xz_m = Eigen::Vector2f(static_cast<float>(x), static_cast<float>(z));
  p.path.push_back(k);
  return true;
}

bool read_person(TomlReader& r, const toml::table& t, Scenario& s) {
  Person p;
  p.source_line = line_of(t);
  p.name = "person " + std::to_string(s.people.size() + 1);
  double height = p.height_m;
  if (!r.only_keys(t, "person.", {"name", "height_m", "path"}) || !r.string_in(t, "person.", "name", p.name, false) ||
      !r.number_in(t, "person.", "height_m", height, false))
    return false;
  if (height < 0.5 || height > 2.5) return r.refuse(*t.get("height_m"), "person.height_m", "must be in [0.5, 2.5]");
  p.height_m = static_cast<float>(height);
  const toml::node* path = t.get("path");
  if (!path) return r.refuse(t, "person.path", "missing");
  const toml::array* keys = path->as_array();
  if (!keys || keys->empty()) return r.refuse(*path, "person.path", "must be a non-empty array of { at_s, x, z }");
  for (const toml::node& k : *keys)
    if (!read_path_key(r, k, p)) return false;
  s.people.push_back(std::move(p));
  return true;
}

bool read_audio(TomlReader& r, const toml::table& t, const fs::path& base_dir, Scenario& s) {
  AudioClip c;
  c.source_line = line_of(t);
  std::string wav;
  if (!r.only_keys(t, "audio.", {"at_s", "wav"}) || !r.number_in(t, "audio.", "at_s", c.at_s, true) ||
      !r.string_in(t, "audio.", "wav", wav, true))
    return false;
  if (!check_time(r, t, "audio.", "at_s", c.at_s)) return false;
  c.wav = fs::path(wav).is_absolute() ? fs::path(wav) : (base_dir / wav).lexically_normal();
  std::error_code ec;
  if (wav.empty() || !fs::is_regular_file(c.wav, ec))
    return r.refuse(*t.get("wav"), "audio.wav", "no such file: " + c.wav.string());
  s.audio.push_back(std::move(c));
  return true;
}

// [[event]]: at_s (or at) and what happens; the one kind so far is `bundle = "FILE"`.
bool read_event(TomlReader& r, const toml::table& t, const fs::path& base_dir, Scenario& s) {
  BundleArrival b;
  b.source_line = line_of(t);
  std::string file;
  if (!r.only_keys(t, "event.", {"at_s", "at", "bundle"})) return false;
  if (t.contains("at_s") == t.contains("at")) return r.refuse(t, "event.at_s", "give the time as at_s (or at), once");
  const char* at_key = t.contains("at_s") ? "at_s" : "at";
  if (!r.number_in(t, "event.", at_key, b.at_s, true) || !r.string_in(t, "event.", "bundle", file, true)) return false;
  if (!check_time(r, t, "event.", at_key, b.at_s)) return false;
  b.bundle = fs::path(file).is_absolute() ? fs::path(file) : (base_dir / file).lexically_normal();
  std::error_code ec;
  if (file.empty() || !fs::is_regular_file(b.bundle, ec))
    return r.refuse(*t.get("bundle"), "event.bundle", "no such file: " + b.bundle.string());
  s.bundles.push_back(std::move(b));
  return true;
}

bool read_room(TomlReader& r, const toml::table& root, Room& room) {
  const toml::node* n = root.get("room");
  if (!n) return true;
  const toml::table* t = n->as_table();
  if (!t) return r.refuse(*n, "room", "must be a table");
  double x_min = room.side_wall_x_min_m, x_max = room.side_wall_x_max_m, back = room.back_wall_z_m;
  if (!r.only_keys(*t, "room.", {"side_wall_x_min_m", "side_wall_x_max_m", "back_wall_z_m"}) ||
      !r.number_in(*t, "room.", "side_wall_x_min_m", x_min, false) ||
      !r.number_in(*t, "room.", "side_wall_x_max_m", x_max, false) ||
      !r.number_in(*t, "room.", "back_wall_z_m", back, false))
    return false;
  room.side_walls = t->contains("side_wall_x_min_m") || t->contains("side_wall_x_max_m");
  if (x_min >= x_max) return r.refuse(*t, "room.side_wall_x_max_m", "must be greater than side_wall_x_min_m");
  if (std::abs(x_min) > 1000 || std::abs(x_max) > 1000 || back > 1000)
    return r.refuse(*t, "room", "walls must be within 1000 m of the origin");
  if (back < 0) return r.refuse(*t->get("back_wall_z_m"), "room.back_wall_z_m", "must be >= 0 (0: no back wall)");
  room.side_wall_x_min_m = static_cast<float>(x_min);
  room.side_wall_x_max_m = static_cast<float>(x_max);
  room.back_wall_z_m = static_cast<float>(back);
  return true;
}

template <class ReadOne>
bool read_all(TomlReader& r, const toml::table& root, const char* key, ReadOne read_one) {
  const toml::array* a = r.table_array_in(root, "", key);
  if (!r.ok()) return false;
  if (!a) return true;
  for (const toml::node& n : *a)
    if (!read_one(*n.as_table())) return false;
  return true;
}

}  // namespace

bool person_floor_at(const Person& person, double t_s, Eigen::Vector2f* floor_xz_m) {
  const auto& path = person.path;
  if (path.empty() || t_s < path.front().at_s || t_s > path.back().at_s) return false;
  std::size_t i = 1;
  while (i < path.size() && path[i].at_s < t_s) ++i;
  if (i == path.size()) {
    *floor_xz_m = path.back().floor_xz_m;
    return true;
  }
  const PathKey& a = path[i - 1];
  const PathKey& b = path[i];
  const float w = static_cast<float>((t_s - a.at_s) / (b.at_s - a.at_s));
  *floor_xz_m = a.floor_xz_m + w * (b.floor_xz_m - a.floor_xz_m);
  return true;
}

Result<Scenario> parse_scenario(std::string_view toml_text, const std::string& source_name,
                                const std::filesystem::path& base_dir) {
  auto parsed = config::parse_toml(toml_text, source_name);
  if (!parsed) return parsed.error();
  const toml::table& root = *parsed;
  TomlReader r(root, source_name);
  Scenario s;
  s.source_name = source_name;
  const bool ok = r.only_keys(root, "", {"scenario", "person", "level", "press", "audio", "room", "event"}) &&
                  read_header(r, root, s) && read_room(r, root, s.room) &&
                  read_all(r, root, "person", [&](const toml::table& t) { return read_person(r, t, s); }) &&
                  read_all(r, root, "level", [&](const toml::table& t) { return read_level(r, t, s); }) &&
                  read_all(r, root, "press", [&](const toml::table& t) { return read_press(r, t, s); }) &&
                  read_all(r, root, "audio", [&](const toml::table& t) { return read_audio(r, t, base_dir, s); }) &&
                  read_all(r, root, "event", [&](const toml::table& t) { return read_event(r, t, base_dir, s); });
  if (!ok) return r.error();
  std::stable_sort(s.bundles.begin(), s.bundles.end(),
                   [](const BundleArrival& a, const BundleArrival& b) { return a.at_s < b.at_s; });
  return s;
}

Result<Scenario> load_scenario(const std::filesystem::path& file) {
  auto text = read_file_text(file.string(), kMaxTextFileBytes);
  if (!text) return text.error();
  const fs::path base = file.parent_path();
  return parse_scenario(*text, file.string(), base.empty() ? fs::path(".") : base);
}

}  // namespace kiosk::hal::sim
