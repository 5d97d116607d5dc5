#include "mapc/compile.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <set>
#include <utility>

#include "blob/strings.hpp"
#include "blob/writer.hpp"
#include "mapc/off_network.hpp"
#include "xxhash.h"

namespace kiosk::mapsrc {
namespace {

using map::kNone;

std::string fmt_point(Vec2d p) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "(%.1f, %.1f)", p.x, p.y);
  return buf;
}

Vec2d centroid(const std::vector<Vec2d>& poly) {
  double a = 0, cx = 0, cy = 0, mx = 0, my = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2d p = poly[i], q = poly[(i + 1) % poly.size()];
    const double c = p.x * q.y - q.x * p.y;
    a += c;
    cx += (p.x + q.x) * c;
    cy += (p.y + q.y) * c;
    mx += p.x;
    my += p.y;
  }
  if (std::fabs(a) < 1e-9) return {mx / double(poly.size()), my / double(poly.size())};
  return {cx / (3 * a), cy / (3 * a)};
}

struct Extent {
  Vec2d min{1e300, 1e300};
  Vec2d max{-1e300, -1e300};
  void add(Vec2d p) {
    min = {std::min(min.x, p.x), std::min(min.y, p.y)};
    max = {std::max(max.x, p.x), std::max(max.y, p.y)};
  }
  bool contains(Vec2d p) const {
    const double eps = 1e-6 * std::max(1.0, std::max(max.x - min.x, max.y - min.y));
    return p.x >= min.x - eps && p.x <= max.x + eps && p.y >= min.y - eps && p.y <= max.y + eps;
  }
};

// Every position the map draws or routes through must lie in the declared extent.
Status check_extent(const MapSource& s, const Extent& e) {
  const std::string ext = "the map extent " + fmt_point(e.min) + "–" + fmt_point(e.max);
  for (const auto& n : s.nodes)
    if (!e.contains(n.at))
      return make_error(s.name + ": node '" + n.id + "' at " + fmt_point(n.at) + " is outside " + ext);
  for (const auto& d : s.destinations) {
    for (const auto& p : d.outline)
      if (!e.contains(p))
        return make_error(s.name + ": destination '" + d.id + "': outline point " + fmt_point(p) + " is outside " +
                          ext);
    if (d.marker && !e.contains(*d.marker))
      return make_error(s.name + ": destination '" + d.id + "': marker is outside " + ext);
  }
  for (const auto& b : s.buildings)
    for (const auto& p : b.outline)
      if (!e.contains(p))
        return make_error(s.name + ": building '" + b.label_en + "': outline point " + fmt_point(p) + " is outside " +
                          ext);
  return {};
}

Result<Extent> map_extent(const MapSource& s) {
  Extent e;
  if (s.placement.extent_min && s.placement.extent_max) {
    e.min = *s.placement.extent_min;
    e.max = *s.placement.extent_max;
    if (!(e.max.x > e.min.x && e.max.y > e.min.y))
      return make_error(s.name + ": extent_max must be above and right of extent_min");
    if (auto st = check_extent(s, e); !st) return st.error();
    return e;
  }
  for (const auto& n : s.nodes) e.add(n.at);
  for (const auto& d : s.destinations)
    for (const auto& p : d.outline) e.add(p);
  for (const auto& b : s.buildings)
    for (const auto& p : b.outline) e.add(p);
  if (!(e.max.x > e.min.x) && !(e.max.y > e.min.y))
    return make_error(s.name + ": the map has no extent (all nodes at one point)");
  return e;
}

// Unique undirected edges, with zero-length ones refused.
Result<std::vector<SourceEdge>> unique_edges(const MapSource& s) {
  std::set<std::pair<std::uint32_t, std::uint32_t>> seen;
  std::vector<SourceEdge> out;
  for (const auto& e : s.edges) {
    if (e.a >= s.nodes.size() || e.b >= s.nodes.size())
      return make_error(s.name + ": edge to a missing node (index " + std::to_string(std::max(e.a, e.b)) + ")");
    const Vec2d a = s.nodes[e.a].at, b = s.nodes[e.b].at;
    if (e.a == e.b || (a.x == b.x && a.y == b.y))
      return make_error(s.name + ": the path between '" + s.nodes[e.a].id + "' and '" + s.nodes[e.b].id +
                        "' has zero length");
    if (seen.insert(std::minmax(e.a, e.b)).second) out.push_back(e);
  }
  return out;
}

std::vector<bool> reachable_from(std::uint32_t start, std::size_t n, const std::vector<SourceEdge>& edges) {
  std::vector<std::vector<std::uint32_t>> adj(n);
  for (const auto& e : edges) {
    adj[e.a].push_back(e.b);
    adj[e.b].push_back(e.a);
  }
  std::vector<bool> seen(n, false);
  std::vector<std::uint32_t> stack{start};
  seen[start] = true;
  while (!stack.empty()) {
    const auto u = stack.back();
    stack.pop_back();
    for (auto v : adj[u])
      if (!seen[v]) seen[v] = true, stack.push_back(v);
  }
  return seen;
}

Status check_source(const MapSource& s) {
  if (s.nodes.empty()) return make_error(s.name + ": no walkable nodes");
  if (s.edges.empty()) return make_error(s.name + ": no walkable paths");
  if (s.here >= s.nodes.size()) return make_error(s.name + ": \"you are here\" node is not set");
  std::set<std::string> ids;
  for (const auto& d : s.destinations) {
    if (!ids.insert(d.id).second) return make_error(s.name + ": duplicate destination id '" + d.id + "'");
    if (d.node >= s.nodes.size()) return make_error(s.name + ": destination '" + d.id + "' refers to a missing node");
  }
  if (!(s.board.width_m > 0 && s.board.height_m > 0)) return make_error(s.name + ": board size must be positive");
  if (2 * s.placement.margin_m >= std::min(s.board.width_m, s.board.height_m))
    return make_error(s.name + ": margin_m leaves no room on the board");
  return {};
}

// The records, in blob order, built from a checked source.
struct Sections {
  map::BoardRecord board{};
  std::vector<map::NodeRecord> nodes;
  std::vector<std::uint32_t> offsets;
  std::vector<map::EdgeRecord> edges;
  std::vector<map::DestinationRecord> dests;
  std::vector<std::uint32_t> aliases;
  blob::StringTableBuilder strings;
};

std::uint32_t opt_string(blob::StringTableBuilder& t, const std::string& s) { return s.empty() ? kNone : t.add(s); }

void build_graph(const MapSource& s, const MapToBoard& place, const std::vector<SourceEdge>& edges, Sections& out) {
  for (const auto& n : s.nodes) {
    const Vec2d b = place.apply(n.at);
    out.nodes.push_back({float(b.x), float(b.y), kNone, 0});
  }
  std::vector<std::vector<map::EdgeRecord>> adj(s.nodes.size());
  for (const auto& e : edges) {
    const auto& a = out.nodes[e.a];
    const auto& b = out.nodes[e.b];
    const float len = std::hypot(a.u_m - b.u_m, a.v_m - b.v_m);
    const float cost = float(len * s.weights[std::uint32_t(e.kind)]);
    adj[e.a].push_back({e.b, len, cost, std::uint32_t(e.kind)});
    adj[e.b].push_back({e.a, len, cost, std::uint32_t(e.kind)});
  }
  out.offsets.push_back(0);
  for (auto& list : adj) {
    out.edges.insert(out.edges.end(), list.begin(), list.end());
    out.offsets.push_back(std::uint32_t(out.edges.size()));
  }
}

void build_destinations(const MapSource& s, const MapToBoard& place, const std::vector<bool>& keep, Sections& out) {
  for (std::size_t i = 0; i < s.destinations.size(); ++i) {
    if (!keep[i]) continue;
    const auto& d = s.destinations[i];
    const Vec2d m = place.apply(marker_of(s, d));
    map::DestinationRecord r{};
    r.id = out.strings.add(d.id);
    r.name_en = opt_string(out.strings, d.name_en);
    r.name_ja = opt_string(out.strings, d.name_ja);
    r.category = opt_string(out.strings, d.category);
    r.first_alias = std::uint32_t(out.aliases.size());
    r.alias_count = std::uint32_t(d.aliases.size());
    for (const auto& a : d.aliases) out.aliases.push_back(out.strings.add(a));
    r.node = d.node;
    r.marker_u_m = float(m.x);
    r.marker_v_m = float(m.y);
    out.dests.push_back(r);
  }
}

double segment_distance(Vec2d p, Vec2d a, Vec2d b) {
  const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

// Distance on the board from p to a destination: to its outline's edge (0 inside), else to
// its marker. A walker passes a building by its wall, not by its centre.
double distance_to(Vec2d p, const std::vector<Vec2d>& outline_board, Vec2d marker_board) {
  if (outline_board.size() < 3) return std::hypot(p.x - marker_board.x, p.y - marker_board.y);
  double best = 1e300;
  bool inside = false;
  for (std::size_t i = 0, j = outline_board.size() - 1; i < outline_board.size(); j = i++) {
    const Vec2d a = outline_board[i], b = outline_board[j];
    best = std::min(best, segment_distance(p, a, b));
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) inside = !inside;
  }
  return inside ? 0.0 : best;
}

// Each node names the closest destination within the landmark radius (board metres).
void assign_landmarks(const MapSource& s, const MapToBoard& place, const std::vector<bool>& keep, Sections& out) {
  struct Shape {
    std::vector<Vec2d> outline;
    Vec2d marker;
  };
  std::vector<Shape> shapes;  // in DEST order (kept destinations only)
  for (std::size_t i = 0; i < s.destinations.size(); ++i) {
    if (!keep[i]) continue;
    Shape sh{{}, {out.dests[shapes.size()].marker_u_m, out.dests[shapes.size()].marker_v_m}};
    for (const auto& p : s.destinations[i].outline) sh.outline.push_back(place.apply(p));
    shapes.push_back(std::move(sh));
  }
  for (auto& n : out.nodes) {
    double best = s.landmark_radius_m;
    for (std::uint32_t d = 0; d < shapes.size(); ++d) {
      const double dist = distance_to({n.u_m, n.v_m}, shapes[d].outline, shapes[d].marker);
      if (dist <= best) best = dist, n.landmark = d;
    }
  }
}

}  // namespace

Vec2d marker_of(const MapSource& source, const SourceDestination& d) {
  if (d.marker) return *d.marker;
  if (d.outline.size() >= 3) return centroid(d.outline);
  return source.nodes[d.node].at;
}

std::vector<map::RegistrationMark> registration_marks(const BoardGeometry& board) {
  const float inset = 0.02f, w = float(board.width_m), h = float(board.height_m);
  return {
      {inset, inset}, {w - inset, inset}, {w - inset, h - inset}, {inset, h - inset}, {w * 0.5f + 0.1f * w, h - inset}};
}

Result<MapToBoard> fit_to_board(const MapSource& s) {
  auto ext = map_extent(s);
  if (!ext) return ext.error();
  const double th = s.placement.rotation_deg * std::numbers::pi / 180.0;
  const double c = std::cos(th), sn = std::sin(th);
  // The extent's corners rotated: their bounding box is what must fit.
  Extent rotated;
  for (Vec2d p : {ext->min, ext->max, Vec2d{ext->min.x, ext->max.y}, Vec2d{ext->max.x, ext->min.y}})
    rotated.add({c * p.x - sn * p.y, sn * p.x + c * p.y});
  const double rw = std::max(rotated.max.x - rotated.min.x, 1e-9);
  const double rh = std::max(rotated.max.y - rotated.min.y, 1e-9);
  const double avail_w = s.board.width_m - 2 * s.placement.margin_m;
  const double avail_h = s.board.height_m - 2 * s.placement.margin_m;
  const double k = std::min(avail_w / rw, avail_h / rh);
  const Vec2d centre{(rotated.min.x + rotated.max.x) / 2, (rotated.min.y + rotated.max.y) / 2};
  MapToBoard t;
  t.scale = k;
  t.m[0] = k * c, t.m[1] = -k * sn, t.m[2] = s.board.width_m / 2 - k * centre.x;
  t.m[3] = k * sn, t.m[4] = k * c, t.m[5] = s.board.height_m / 2 - k * centre.y;
  return t;
}

namespace {

// Which destinations a visitor can be guided to: their node is reachable from "you are here"
// and they lie within options.max_off_network_m of a walkable way.
std::vector<bool> reachable_destinations(const MapSource& s, const std::vector<SourceEdge>& edges,
                                         const CompileOptions& options, CompileReport& report) {
  const auto reach = reachable_from(s.here, s.nodes.size(), edges);
  std::vector<bool> keep(s.destinations.size(), true);
  for (std::size_t i = 0; i < s.destinations.size(); ++i) {
    const auto& d = s.destinations[i];
    keep[i] = reach[d.node] && !(d.off_network_m > options.max_off_network_m);
    report.destinations.push_back({d.id, d.name_en, d.name_ja, keep[i]});
    if (!keep[i]) report.unreachable.push_back(d.id);
  }
  return keep;
}

std::string metres(double m) {
  char text[48];
  if (!std::isfinite(m)) {
    std::snprintf(text, sizeof text, "more than %.0f m", kOffNetworkSearchM);
    return text;
  }
  std::snprintf(text, sizeof text, "%.0f m", m);
  return text;
}

Error unreachable_error(const MapSource& s, const CompileOptions& options, const std::vector<bool>& keep) {
  std::string cut_off, far;
  for (std::size_t i = 0; i < s.destinations.size(); ++i) {
    if (keep[i]) continue;
    const auto& d = s.destinations[i];
    if (d.off_network_m > options.max_off_network_m)
      far += (far.empty() ? "" : ", ") + d.id + " (" + metres(d.off_network_m) + ")";
    else cut_off += (cut_off.empty() ? "" : ", ") + d.id;
  }
  std::string what;
  if (!cut_off.empty())
    what = "destinations not reachable from \"you are here\" (node '" + s.nodes[s.here].id + "'): " + cut_off;
  if (!far.empty())
    what += (what.empty() ? "" : "; ") + std::string("destinations farther than ") + metres(options.max_off_network_m) +
            " from any walkable way of the network: " + far;
  return Error{s.name + ": " + what + " (--drop-unreachable leaves them out)"};
}

}  // namespace

namespace {

// map.blob's build id, as motion.blob has one: derived from what was compiled, the XXH3-128 of
// the blob written with a zero id (every section, its padding and the content version). The
// same inputs and options give the same id; any change to them gives another.
Status seal_build_id(blob::BlobWriter& w) {
  auto unsealed = w.finish();
  if (!unsealed) return unsealed.error();
  const XXH128_hash_t h = XXH3_128bits(unsealed->data(), unsealed->size());
  std::array<std::uint8_t, 16> id{};
  for (int i = 0; i < 8; ++i) {
    id[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(h.low64 >> (8 * i));
    id[static_cast<std::size_t>(8 + i)] = static_cast<std::uint8_t>(h.high64 >> (8 * i));
  }
  w.set_build_id(std::span<const std::uint8_t, 16>(id));
  return {};
}

}  // namespace

Result<CompiledMap> compile_map(const MapSource& s, const CompileOptions& options) {
  if (auto st = check_source(s); !st) return st.error();
  auto edges = unique_edges(s);
  if (!edges) return edges.error();
  auto place = fit_to_board(s);
  if (!place) return place.error();

  CompiledMap out;
  out.placement = *place;
  auto keep = reachable_destinations(s, *edges, options, out.report);
  if (!out.report.unreachable.empty() && !options.drop_unreachable) return unreachable_error(s, options, keep);

  Sections sec;
  build_graph(s, *place, *edges, sec);
  build_destinations(s, *place, keep, sec);
  assign_landmarks(s, *place, keep, sec);
  out.marks = registration_marks(s.board);

  auto& b = sec.board;
  b.width_m = float(s.board.width_m);
  b.height_m = float(s.board.height_m);
  b.lower_edge_m = float(s.board.lower_edge_m);
  b.ground_m_per_board_m = float(1.0 / place->scale);
  for (int i = 0; i < 6; ++i) b.map_to_board[i] = float(place->m[i]);
  b.north_deg = float(s.placement.rotation_deg);
  b.here_node = s.here;
  b.title_en = opt_string(sec.strings, s.title_en);
  b.title_ja = opt_string(sec.strings, s.title_ja);
  b.attribution = opt_string(sec.strings, s.attribution);

  blob::BlobWriter w(map::kMapKind);
  w.set_content_version(options.content_version);
  w.add_array(map::kTagBoard, std::vector<map::BoardRecord>{b});
  w.add_array(map::kTagNodes, sec.nodes);
  w.add_array(map::kTagEdgeOffsets, sec.offsets);
  w.add_array(map::kTagEdges, sec.edges);
  w.add_array(map::kTagDestinations, sec.dests);
  w.add_array(map::kTagAliases, sec.aliases);
  w.add_array(map::kTagRegistration, out.marks);
  const auto& str = sec.strings.bytes();
  w.add_section(map::kTagStrings, std::as_bytes(std::span<const char>(str)), str.size());
  if (Status s_id = seal_build_id(w); !s_id) return s_id.error();
  auto bytes = w.finish();
  if (!bytes) return bytes.error();
  out.blob = std::move(*bytes);

  out.report.nodes = s.nodes.size();
  out.report.edges = edges->size();
  out.report.board_w_m = s.board.width_m;
  out.report.board_h_m = s.board.height_m;
  out.report.ground_m_per_board_m = 1.0 / place->scale;
  return out;
}

}  // namespace kiosk::mapsrc
