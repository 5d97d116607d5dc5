#include "mapc/toml_source.hpp"

#include <cmath>
#include <map>
#include <toml++/toml.h>

#include "config/toml_reader.hpp"
#include "core/file_io.hpp"

namespace kiosk::mapsrc {
namespace {

// Collects the source name so every error carries "<file>:<line>: ".
class Parser {
 public:
  Parser(const toml::table& root, std::string name) : root_(&root), name_(name), reader_(root, std::move(name)) {}

  Result<MapSource> run(const toml::table& root);

 private:
  // "<file>:<line>: <key>: <what>", as every config reader says it (runtime/config); a missing
  // node is reported at the document's first line.
  Error error_at(const toml::node* node, const std::string& key, const std::string& what) const {
    config::TomlReader r(*root_, name_);
    r.fail(node ? node : root_, key, what);
    return r.error();
  }

  Status read_map(const toml::table& root, MapSource& out);
  Status read_board(const toml::table& root, MapSource& out);
  Status read_weights(const toml::table& root, MapSource& out);
  Status read_nodes(const toml::table& root, MapSource& out);
  Status read_paths(const toml::table& root, MapSource& out);
  Status read_destinations(const toml::table& root, MapSource& out);
  Status read_buildings(const toml::table& root, MapSource& out);

  Result<double> number(const toml::node& n, const std::string& what) const;
  Status opt_number(const toml::table& t, const char* key, double& out) const;
  Status opt_string(const toml::table& t, const char* key, std::string& out) const;
  Result<Vec2d> vec2(const toml::node& n, const std::string& what) const;
  Result<std::vector<Vec2d>> polygon(const toml::node& n, const std::string& what) const;
  Result<std::uint32_t> node_ref(const toml::node& n, const std::string& what) const;

  // Keys a table may have; any other is refused as "file:line: table.key: unknown key".
  Status known_keys(const toml::table& t, std::string_view prefix, std::initializer_list<std::string_view> allowed) {
    if (reader_.only_keys(t, prefix, allowed)) return {};
    return reader_.error();
  }

  const toml::table* root_;
  std::string name_;
  config::TomlReader reader_;
  std::map<std::string, std::uint32_t, std::less<>> node_index_;
};

Result<double> Parser::number(const toml::node& n, const std::string& what) const {
  if (auto v = n.value<double>(); v && std::isfinite(*v)) return *v;
  return error_at(&n, what, "must be a finite number");
}

Status Parser::opt_number(const toml::table& t, const char* key, double& out) const {
  const toml::node* n = t.get(key);
  if (!n) return {};
  auto v = number(*n, key);
  if (!v) return v.error();
  out = *v;
  return {};
}

Status Parser::opt_string(const toml::table& t, const char* key, std::string& out) const {
  const toml::node* n = t.get(key);
  if (!n) return {};
  if (!n->is_string()) return error_at(n, key, "must be a string");
  out = *n->value<std::string>();
  return {};
}

Result<Vec2d> Parser::vec2(const toml::node& n, const std::string& what) const {
  const toml::array* a = n.as_array();
  if (!a || a->size() != 2) return error_at(&n, what, "must be [x, y]");
  auto x = number(*a->get(0), what + "[0]");
  if (!x) return x.error();
  auto y = number(*a->get(1), what + "[1]");
  if (!y) return y.error();
  return Vec2d{*x, *y};
}

Result<std::vector<Vec2d>> Parser::polygon(const toml::node& n, const std::string& what) const {
  const toml::array* a = n.as_array();
  if (!a || a->size() < 3) return error_at(&n, what, "must be a list of at least 3 [x, y]");
  std::vector<Vec2d> points;
  for (const toml::node& p : *a) {
    auto v = vec2(p, what + " point");
    if (!v) return v.error();
    points.push_back(*v);
  }
  return points;
}

Result<std::uint32_t> Parser::node_ref(const toml::node& n, const std::string& what) const {
  auto id = n.value<std::string>();
  if (!id) return error_at(&n, what, "must be a node id (string)");
  auto it = node_index_.find(*id);
  if (it == node_index_.end()) return error_at(&n, what, "unknown node '" + *id + "'");
  return it->second;
}

Status Parser::read_map(const toml::table& root, MapSource& out) {
  const toml::table* m = root["map"].as_table();
  if (!m) return error_at(nullptr, "map", "missing [map] table");
  Status s = known_keys(*m, "map.",
                        {"title_en", "title_ja", "attribution", "rotation_deg", "margin_m", "landmark_radius_m",
                         "extent_min", "extent_max", "here"});
  if (!s) return s;
  if (s = opt_string(*m, "title_en", out.title_en); !s) return s;
  if (s = opt_string(*m, "title_ja", out.title_ja); !s) return s;
  if (s = opt_string(*m, "attribution", out.attribution); !s) return s;
  if (s = opt_number(*m, "rotation_deg", out.placement.rotation_deg); !s) return s;
  if (s = opt_number(*m, "margin_m", out.placement.margin_m); !s) return s;
  if (s = opt_number(*m, "landmark_radius_m", out.landmark_radius_m); !s) return s;
  for (const char* key : {"extent_min", "extent_max"}) {
    if (const toml::node* n = m->get(key)) {
      auto v = vec2(*n, std::string("map.") + key);
      if (!v) return v.error();
      (std::string_view(key) == "extent_min" ? out.placement.extent_min : out.placement.extent_max) = *v;
    }
  }
  if (out.placement.extent_min.has_value() != out.placement.extent_max.has_value())
    return error_at(m, "map.extent_min", "give both extent_min and extent_max, or neither");
  const toml::node* here = m->get("here");
  if (!here) return error_at(m, "map.here", "missing: [map] needs here = \"<node id>\" (\"you are here\")");
  auto h = node_ref(*here, "map.here");
  if (!h) return h.error();
  out.here = *h;
  return {};
}

Status Parser::read_board(const toml::table& root, MapSource& out) {
  const toml::table* b = root["board"].as_table();
  if (!b) return {};  // the default board
  Status s = known_keys(*b, "board.", {"width_m", "height_m", "lower_edge_m"});
  if (!s) return s;
  if (s = opt_number(*b, "width_m", out.board.width_m); !s) return s;
  if (s = opt_number(*b, "height_m", out.board.height_m); !s) return s;
  if (s = opt_number(*b, "lower_edge_m", out.board.lower_edge_m); !s) return s;
  if (out.board.width_m <= 0 || out.board.height_m <= 0)
    return error_at(b, "board.width_m", "width_m and height_m must be positive");
  return {};
}

Status Parser::read_weights(const toml::table& root, MapSource& out) {
  const toml::table* w = root["weights"].as_table();
  if (!w) return {};
  if (Status s = known_keys(*w, "weights.", {"footway", "steps", "road", "ramp"}); !s) return s;
  const char* keys[] = {"footway", "steps", "road", "ramp"};
  for (std::uint32_t k = 0; k < map::kPathKindCount; ++k) {
    if (auto s = opt_number(*w, keys[k], out.weights[k]); !s) return s;
    if (out.weights[k] <= 0) return error_at(w, std::string("weights.") + keys[k], "must be > 0");
  }
  return {};
}

Status Parser::read_nodes(const toml::table& root, MapSource& out) {
  const toml::table* nodes = root["nodes"].as_table();
  if (!nodes || nodes->empty()) return error_at(nullptr, "nodes", "missing [nodes] (id = [x, y] lines)");
  for (const auto& [key, value] : *nodes) {
    auto at = vec2(value, "nodes." + std::string(key.str()));
    if (!at) return at.error();
    node_index_.emplace(std::string(key.str()), std::uint32_t(out.nodes.size()));
    out.nodes.push_back({std::string(key.str()), *at});
  }
  return {};
}

map::PathKind kind_of(std::string_view s, bool& ok) {
  ok = true;
  if (s == "footway") return map::PathKind::footway;
  if (s == "steps") return map::PathKind::steps;
  if (s == "road") return map::PathKind::road;
  if (s == "ramp") return map::PathKind::ramp;
  ok = false;
  return map::PathKind::footway;
}

Status Parser::read_paths(const toml::table& root, MapSource& out) {
  const toml::array* paths = root["path"].as_array();
  if (!paths || paths->empty()) return error_at(nullptr, "path", "missing [[path]] entries");
  for (const toml::node& p : *paths) {
    const toml::table* t = p.as_table();
    if (!t) return error_at(&p, "path", "must be a table ([[path]])");
    if (Status s = known_keys(*t, "path.", {"kind", "nodes"}); !s) return s;
    std::string kind_text = "footway";
    if (auto s = opt_string(*t, "kind", kind_text); !s) return s;
    bool ok = false;
    const map::PathKind kind = kind_of(kind_text, ok);
    if (!ok)
      return error_at(t->get("kind"), "path.kind",
                      "unknown path kind '" + kind_text + "' (footway, steps, road, ramp)");
    const toml::array* ids = (*t)["nodes"].as_array();
    if (!ids || ids->size() < 2) return error_at(t, "path.nodes", "must list at least 2 node ids");
    std::uint32_t prev = map::kNone;
    for (const toml::node& id : *ids) {
      auto n = node_ref(id, "path.nodes");
      if (!n) return n.error();
      if (prev != map::kNone) {
        if (prev == *n) return error_at(&id, "path.nodes", "path repeats node '" + out.nodes[*n].id + "'");
        out.edges.push_back({prev, *n, kind});
      }
      prev = *n;
    }
  }
  return {};
}

Status Parser::read_destinations(const toml::table& root, MapSource& out) {
  const toml::array* dests = root["destination"].as_array();
  if (!dests) return {};
  std::map<std::string, const toml::node*, std::less<>> seen;
  for (const toml::node& d : *dests) {
    const toml::table* t = d.as_table();
    if (!t) return error_at(&d, "destination", "must be a table ([[destination]])");
    SourceDestination dest;
    Status s = known_keys(*t, "destination.",
                          {"id", "name_en", "name_ja", "category", "node", "marker", "outline", "aliases"});
    if (!s) return s;
    if (s = opt_string(*t, "id", dest.id); !s) return s;
    if (dest.id.empty()) return error_at(t, "destination.id", "missing (every destination needs an id)");
    if (!seen.emplace(dest.id, t).second)
      return error_at(t->get("id"), "destination.id", "duplicate destination id '" + dest.id + "'");
    if (s = opt_string(*t, "name_en", dest.name_en); !s) return s;
    if (s = opt_string(*t, "name_ja", dest.name_ja); !s) return s;
    if (s = opt_string(*t, "category", dest.category); !s) return s;
    if (dest.name_en.empty()) return error_at(t, "destination.name_en", "destination '" + dest.id + "' needs name_en");
    const toml::node* node = t->get("node");
    if (!node) return error_at(t, "destination.node", "destination '" + dest.id + "' needs node = \"<node id>\"");
    auto n = node_ref(*node, "destination.node");
    if (!n) return n.error();
    dest.node = *n;
    if (const toml::node* m = t->get("marker")) {
      auto v = vec2(*m, "destination.marker");
      if (!v) return v.error();
      dest.marker = *v;
    }
    if (const toml::node* o = t->get("outline")) {
      auto poly = polygon(*o, "destination.outline");
      if (!poly) return poly.error();
      dest.outline = std::move(*poly);
    }
    if (const toml::node* a = t->get("aliases")) {
      const toml::array* arr = a->as_array();
      if (!arr) return error_at(a, "destination.aliases", "must be a list of strings");
      for (const toml::node& alias : *arr) {
        auto text = alias.value<std::string>();
        if (!text) return error_at(&alias, "destination.aliases", "must be a list of strings");
        dest.aliases.push_back(*text);
      }
    }
    out.destinations.push_back(std::move(dest));
  }
  return {};
}

Status Parser::read_buildings(const toml::table& root, MapSource& out) {
  const toml::array* blds = root["building"].as_array();
  if (!blds) return {};
  for (const toml::node& b : *blds) {
    const toml::table* t = b.as_table();
    if (!t) return error_at(&b, "building", "must be a table ([[building]])");
    SourceBuilding bld;
    Status s = known_keys(*t, "building.", {"label_en", "label_ja", "outline"});
    if (!s) return s;
    if (s = opt_string(*t, "label_en", bld.label_en); !s) return s;
    if (s = opt_string(*t, "label_ja", bld.label_ja); !s) return s;
    const toml::node* o = t->get("outline");
    if (!o) return error_at(t, "building.outline", "missing (every building needs an outline)");
    auto poly = polygon(*o, "building.outline");
    if (!poly) return poly.error();
    bld.outline = std::move(*poly);
    out.buildings.push_back(std::move(bld));
  }
  return {};
}

Result<MapSource> Parser::run(const toml::table& root) {
  MapSource out;
  out.name = name_;
  Status s = known_keys(root, "", {"map", "board", "weights", "nodes", "path", "destination", "building"});
  if (!s) return s.error();
  if (s = read_nodes(root, out); !s) return s.error();
  if (s = read_map(root, out); !s) return s.error();
  if (s = read_board(root, out); !s) return s.error();
  if (s = read_weights(root, out); !s) return s.error();
  if (s = read_paths(root, out); !s) return s.error();
  if (s = read_destinations(root, out); !s) return s.error();
  if (s = read_buildings(root, out); !s) return s.error();
  return out;
}

}  // namespace

Result<MapSource> parse_map_toml(std::string_view text, const std::string& name) {
  auto root = config::parse_toml(text, name);
  if (!root) return root.error();
  try {
    return Parser(*root, name).run(*root);
  } catch (const std::exception& e) {
    return make_error(name + ": " + e.what());
  }
}

Result<MapSource> read_map_toml(const std::string& path) {
  auto text = read_file_text(path, kMaxTextFileBytes);
  if (!text) return text.error();
  return parse_map_toml(*text, path);
}

}  // namespace kiosk::mapsrc
