#include "mapc/osm_source.hpp"

#include "core/file_io.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <string_view>
#include <unordered_map>

#include <osmium/handler.hpp>
#include <osmium/handler/node_locations_for_ways.hpp>
#include <osmium/index/map/flex_mem.hpp>
#include <osmium/io/any_input.hpp>
#include <osmium/visitor.hpp>

#include "mapc/compile.hpp"
#include "mapc/off_network.hpp"

namespace kiosk::mapsrc {
namespace {

struct WalkWay {
  std::vector<std::pair<osmium::object_id_type, osmium::Location>> nodes;
  map::PathKind kind;
};

struct Feature {
  std::string name_en, name_ja, category;
  std::vector<std::string> aliases;
  std::vector<osmium::Location> outline;  // a way's nodes, or one location for a node
  bool building = false;
};

std::optional<map::PathKind> walk_kind(const osmium::TagList& tags) {
  const char* hw = tags["highway"];
  if (!hw) return std::nullopt;
  if (const char* foot = tags["foot"]; foot && std::string_view(foot) == "no") return std::nullopt;
  const std::string_view h(hw);
  if (h == "footway" || h == "path" || h == "pedestrian" || h == "cycleway" || h == "track" || h == "corridor" ||
      h == "bridleway")
    return map::PathKind::footway;
  if (h == "steps") return map::PathKind::steps;
  if (h == "service" || h == "residential" || h == "living_street" || h == "unclassified" || h == "tertiary" ||
      h == "secondary" || h == "primary")
    return map::PathKind::road;  // walked on the sidewalk; motorways and trunks are left out
  return std::nullopt;
}

// The kind of place a named object is, or "" when it is no destination.
std::string destination_category(const osmium::TagList& tags) {
  for (const char* key : {"amenity", "shop", "tourism", "leisure", "office"})
    if (const char* v = tags[key]) return v;
  if (const char* r = tags["railway"]; r && (std::string_view(r) == "station" || std::string_view(r) == "halt"))
    return "station";
  if (const char* p = tags["public_transport"]; p && std::string_view(p) == "station") return "station";
  if (tags["building"]) return "building";
  return {};
}

class Collector : public osmium::handler::Handler {
 public:
  std::vector<WalkWay> ways;
  std::vector<Feature> features;
  std::vector<std::vector<osmium::Location>> buildings;  // every building outline (drawn)

  void node(const osmium::Node& n) { add_feature(n.tags(), {n.location()}, false); }

  void way(const osmium::Way& w) {
    const auto& tags = w.tags();
    std::vector<osmium::Location> locs;
    for (const auto& nr : w.nodes()) locs.push_back(nr.location());
    if (auto kind = walk_kind(tags)) {
      WalkWay way{{}, *kind};
      for (const auto& nr : w.nodes()) way.nodes.emplace_back(nr.positive_ref(), nr.location());
      ways.push_back(std::move(way));
    }
    const bool is_building = tags["building"] != nullptr;
    if (is_building && w.is_closed()) buildings.push_back(locs);
    if (w.is_closed()) add_feature(tags, std::move(locs), is_building);
  }

 private:
  void add_feature(const osmium::TagList& tags, std::vector<osmium::Location> outline, bool building) {
    const char* name = tags["name:en"] ? tags["name:en"] : tags["name"];
    if (!name) return;
    std::string category = destination_category(tags);
    if (category.empty()) return;
    Feature f{name, tags["name:ja"] ? tags["name:ja"] : "", std::move(category), {}, std::move(outline), building};
    for (const char* key : {"short_name", "alt_name", "official_name", "ref", "name"})
      if (const char* v = tags[key]; v && f.name_en != v) f.aliases.emplace_back(v);
    features.push_back(std::move(f));
  }
};

// Local equirectangular projection around a centre: metres east and north. Plenty accurate
// over a campus or a neighbourhood.
struct Projection {
  double lat0, lon0, kx, ky;
  explicit Projection(double lat, double lon) : lat0(lat), lon0(lon) {
    constexpr double R = 6371008.8;
    ky = R * std::numbers::pi / 180.0;
    kx = ky * std::cos(lat * std::numbers::pi / 180.0);
  }
  Vec2d operator()(osmium::Location l) const { return {(l.lon() - lon0) * kx, (l.lat() - lat0) * ky}; }
};

std::string slug(std::string_view name) {
  std::string s;
  for (char c : name) {
    if ((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9')) s += c;
    else if (c >= 'A' && c <= 'Z') s += char(c - 'A' + 'a');
    else if (!s.empty() && s.back() != '-') s += '-';
  }
  while (!s.empty() && s.back() == '-') s.pop_back();
  return s.empty() ? "place" : s;
}

std::uint32_t find_root(std::vector<std::uint32_t>& parent, std::uint32_t x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

// Keeps the nodes and edges of the largest connected part of the network.
void keep_largest_component(MapSource& s) {
  std::vector<std::uint32_t> parent(s.nodes.size());
  std::iota(parent.begin(), parent.end(), 0u);
  for (const auto& e : s.edges) parent[find_root(parent, e.a)] = find_root(parent, e.b);
  std::vector<std::uint32_t> size(s.nodes.size(), 0);
  for (std::uint32_t i = 0; i < s.nodes.size(); ++i) ++size[find_root(parent, i)];
  const auto best = std::uint32_t(std::max_element(size.begin(), size.end()) - size.begin());
  std::vector<std::uint32_t> remap(s.nodes.size(), map::kNone);
  std::vector<SourceNode> nodes;
  for (std::uint32_t i = 0; i < s.nodes.size(); ++i)
    if (find_root(parent, i) == best) remap[i] = std::uint32_t(nodes.size()), nodes.push_back(std::move(s.nodes[i]));
  std::vector<SourceEdge> edges;
  for (const auto& e : s.edges)
    if (remap[e.a] != map::kNone) edges.push_back({remap[e.a], remap[e.b], e.kind});
  s.nodes = std::move(nodes);
  s.edges = std::move(edges);
}

std::uint32_t nearest_node(const MapSource& s, Vec2d p) {
  std::uint32_t best = 0;
  double best_d2 = 1e300;
  for (std::uint32_t i = 0; i < s.nodes.size(); ++i) {
    const double dx = s.nodes[i].at.x - p.x, dy = s.nodes[i].at.y - p.y;
    if (dx * dx + dy * dy < best_d2) best_d2 = dx * dx + dy * dy, best = i;
  }
  return best;
}

void build_network(const Collector& c, const osmium::Box& box, const Projection& proj, const OsmOptions& o,
                   MapSource& s) {
  std::unordered_map<osmium::object_id_type, std::uint32_t> index;
  auto node_of = [&](osmium::object_id_type id, osmium::Location l) -> std::uint32_t {
    if (!l.valid() || (box.valid() && !box.contains(l))) return map::kNone;
    auto [it, added] = index.emplace(id, std::uint32_t(s.nodes.size()));
    if (added) s.nodes.push_back({"osm:" + std::to_string(id), proj(l)});
    return it->second;
  };
  for (const auto& w : c.ways) {
    std::uint32_t prev = map::kNone;
    for (const auto& [id, loc] : w.nodes) {
      const std::uint32_t n = node_of(id, loc);
      if (prev != map::kNone && n != map::kNone && prev != n) {
        const Vec2d a = s.nodes[prev].at, b = s.nodes[n].at;
        if (a.x != b.x || a.y != b.y) s.edges.push_back({prev, n, w.kind});
      }
      prev = n;
    }
  }
  s.weights[std::uint32_t(map::PathKind::steps)] = o.steps_weight;
  s.weights[std::uint32_t(map::PathKind::road)] = o.road_weight;
}

void add_destinations(const Collector& c, const osmium::Box& box, const Projection& proj, MapSource& s) {
  const NetworkIndex network(s, 25.0);
  std::unordered_map<std::string, int> used;
  for (const auto& f : c.features) {
    std::vector<Vec2d> outline;
    bool inside = true;
    for (auto l : f.outline) {
      if (!l.valid() || (box.valid() && !box.contains(l))) inside = false;
      else outline.push_back(proj(l));
    }
    if (!inside || outline.empty()) continue;  // partly outside the extract: not on this map
    SourceDestination d;
    d.id = slug(f.name_en);
    if (int n = ++used[d.id]; n > 1) d.id += "-" + std::to_string(n);
    d.name_en = f.name_en;
    d.name_ja = f.name_ja;
    d.category = f.category;
    d.aliases = f.aliases;
    if (outline.size() >= 4) {
      outline.pop_back();  // closed way: the last node repeats the first
      d.outline = std::move(outline);
    } else {
      d.marker = outline.front();
    }
    d.node = 0;  // marker_of() needs a node only when there is neither outline nor marker
    d.node = nearest_node(s, marker_of(s, d));
    d.off_network_m = network.distance_m(s, d, kOffNetworkSearchM);
    s.destinations.push_back(std::move(d));
  }
}

}  // namespace

constexpr std::size_t kMaxOsmFileBytes = std::size_t{512} << 20;

Result<MapSource> read_osm(const std::string& path, const OsmOptions& o) {
  MapSource s;
  s.name = path;
  s.attribution = kOsmAttribution;
  s.board = o.board;
  s.placement = o.placement;
  s.placement.extent_min.reset();
  s.placement.extent_max.reset();
  // libosmium opens the file itself: the same door as every other reader first (a FIFO or
  // /dev/zero would hang or fill memory). Extracts for one campus are a few MB.
  if (Status st = check_input_file(path, kMaxOsmFileBytes); !st) return st.error();
  Collector c;
  osmium::Box box;
  try {
    osmium::io::Reader reader{path, osmium::osm_entity_bits::node | osmium::osm_entity_bits::way};
    box = reader.header().box();
    using Index = osmium::index::map::FlexMem<osmium::unsigned_object_id_type, osmium::Location>;
    Index index;
    osmium::handler::NodeLocationsForWays<Index> locations{index};
    locations.ignore_errors();  // ways whose nodes are missing from the extract: skipped later
    osmium::apply(reader, locations, c);
    reader.close();
  } catch (const std::exception& e) {
    return make_error(path + ": " + e.what());
  }
  if (c.ways.empty())
    return make_error(path +
                      ": no walkable ways (footway, path, steps, pedestrian, service or "
                      "residential highways)");
  double lat0 = 0, lon0 = 0;
  if (box.valid()) {
    lat0 = (box.bottom_left().lat() + box.top_right().lat()) / 2;
    lon0 = (box.bottom_left().lon() + box.top_right().lon()) / 2;
  } else {
    osmium::Box all;
    for (const auto& w : c.ways)
      for (const auto& [id, l] : w.nodes)
        if (l.valid()) all.extend(l);
    if (!all.valid()) return make_error(path + ": walkable ways have no node positions");
    lat0 = (all.bottom_left().lat() + all.top_right().lat()) / 2;
    lon0 = (all.bottom_left().lon() + all.top_right().lon()) / 2;
  }
  const Projection proj(lat0, lon0);
  build_network(c, box, proj, o, s);
  if (s.edges.empty()) return make_error(path + ": no walkable ways inside the extract's bounds");
  keep_largest_component(s);
  s.title_en = box.valid() ? "OpenStreetMap extract" : "OpenStreetMap";

  // "You are here": the node nearest the centre of the network (or the given position).
  Vec2d centre{0, 0};
  if (o.here) {
    centre = proj(osmium::Location(o.here->lon, o.here->lat));
  } else {
    Vec2d lo{1e300, 1e300}, hi{-1e300, -1e300};
    for (const auto& n : s.nodes)
      lo = {std::min(lo.x, n.at.x), std::min(lo.y, n.at.y)}, hi = {std::max(hi.x, n.at.x), std::max(hi.y, n.at.y)};
    centre = {(lo.x + hi.x) / 2, (lo.y + hi.y) / 2};
  }
  s.here = nearest_node(s, centre);
  add_destinations(c, box, proj, s);
  for (const auto& outline : c.buildings) {
    SourceBuilding b;
    bool inside = outline.size() >= 4;
    for (auto l : outline) {
      if (!l.valid() || (box.valid() && !box.contains(l))) inside = false;
      else b.outline.push_back(proj(l));
    }
    if (!inside) continue;
    b.outline.pop_back();
    s.buildings.push_back(std::move(b));
  }
  return s;
}

}  // namespace kiosk::mapsrc
