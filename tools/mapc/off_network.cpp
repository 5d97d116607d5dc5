#include "mapc/off_network.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace kiosk::mapsrc {
namespace {

double point_segment_distance(Vec2d p, Vec2d a, Vec2d b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

double cross(Vec2d o, Vec2d a, Vec2d b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }

bool segments_cross(Vec2d a, Vec2d b, Vec2d c, Vec2d d) {
  const double d1 = cross(c, d, a), d2 = cross(c, d, b), d3 = cross(a, b, c), d4 = cross(a, b, d);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}

double segment_segment_distance(Vec2d a, Vec2d b, Vec2d c, Vec2d d) {
  if (segments_cross(a, b, c, d)) return 0.0;
  return std::min({point_segment_distance(a, c, d), point_segment_distance(b, c, d), point_segment_distance(c, a, b),
                   point_segment_distance(d, a, b)});
}

bool inside(const std::vector<Vec2d>& polygon, Vec2d p) {
  bool in = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Vec2d a = polygon[i], b = polygon[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) in = !in;
  }
  return in;
}

}  // namespace

NetworkIndex::NetworkIndex(const MapSource& source, double cell_m) : source_(source), cell_m_(std::max(cell_m, 1.0)) {
  Vec2d lo{std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};
  Vec2d hi{std::numeric_limits<double>::lowest(), std::numeric_limits<double>::lowest()};
  for (const auto& n : source.nodes)
    lo = {std::min(lo.x, n.at.x), std::min(lo.y, n.at.y)}, hi = {std::max(hi.x, n.at.x), std::max(hi.y, n.at.y)};
  if (source.nodes.empty()) lo = hi = {0, 0};
  origin_ = lo;
  // A network spread far beyond the cell size gets coarser cells rather than a huge grid.
  const double span = std::max(hi.x - lo.x, hi.y - lo.y);
  cell_m_ = std::max(cell_m_, span / 1024.0);
  columns_ = int((hi.x - lo.x) / cell_m_) + 1;
  rows_ = int((hi.y - lo.y) / cell_m_) + 1;
  cells_.resize(std::size_t(columns_) * std::size_t(rows_));
  for (std::uint32_t e = 0; e < source.edges.size(); ++e) {
    const Vec2d a = source.nodes[source.edges[e].a].at, b = source.nodes[source.edges[e].b].at;
    const int c0 = int((std::min(a.x, b.x) - lo.x) / cell_m_), c1 = int((std::max(a.x, b.x) - lo.x) / cell_m_);
    const int r0 = int((std::min(a.y, b.y) - lo.y) / cell_m_), r1 = int((std::max(a.y, b.y) - lo.y) / cell_m_);
    for (int r = r0; r <= r1; ++r)
      for (int c = c0; c <= c1; ++c) cells_[std::size_t(r) * std::size_t(columns_) + std::size_t(c)].push_back(e);
  }
}

template <class F>
void NetworkIndex::for_cells_near(Vec2d lo, Vec2d hi, double search_m, F&& visit) const {
  auto column = [&](double x) { return std::clamp(int(std::floor((x - origin_.x) / cell_m_)), 0, columns_ - 1); };
  auto row = [&](double y) { return std::clamp(int(std::floor((y - origin_.y) / cell_m_)), 0, rows_ - 1); };
  const int c0 = column(lo.x - search_m), c1 = column(hi.x + search_m);
  const int r0 = row(lo.y - search_m), r1 = row(hi.y + search_m);
  for (int r = r0; r <= r1; ++r)
    for (int c = c0; c <= c1; ++c)
      for (std::uint32_t e : cells_[std::size_t(r) * std::size_t(columns_) + std::size_t(c)]) visit(e);
}

double NetworkIndex::point_distance(Vec2d p, double search_m) const {
  double best = std::numeric_limits<double>::infinity();
  for_cells_near(p, p, search_m, [&](std::uint32_t e) {
    const auto& edge = source_.edges[e];
    best = std::min(best, point_segment_distance(p, source_.nodes[edge.a].at, source_.nodes[edge.b].at));
  });
  return best;
}

double NetworkIndex::segment_distance(Vec2d a, Vec2d b, double search_m) const {
  double best = std::numeric_limits<double>::infinity();
  const Vec2d lo{std::min(a.x, b.x), std::min(a.y, b.y)}, hi{std::max(a.x, b.x), std::max(a.y, b.y)};
  for_cells_near(lo, hi, search_m, [&](std::uint32_t e) {
    const auto& edge = source_.edges[e];
    best = std::min(best, segment_segment_distance(a, b, source_.nodes[edge.a].at, source_.nodes[edge.b].at));
  });
  return best;
}

double NetworkIndex::distance_m(const MapSource& source, const SourceDestination& d, double search_m) const {
  if (d.outline.size() >= 3) {
    // A walkway ending inside the building (or crossing it) is at distance 0.
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < d.outline.size(); ++i)
      best = std::min(best, segment_distance(d.outline[i], d.outline[(i + 1) % d.outline.size()], search_m));
    if (best > 0 && inside(d.outline, source.nodes[d.node].at)) best = 0;
    return best;
  }
  if (d.marker) return point_distance(*d.marker, search_m);
  return 0.0;  // the place is its node
}

}  // namespace kiosk::mapsrc
