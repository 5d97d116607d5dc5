#include "map/route_finder.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace kiosk::map {

RouteFinder::RouteFinder(const MapView& map) : map_(&map) {
  const auto n = map.nodes().size();
  g_.assign(n, 0.0f);
  parent_.assign(n, kNone);
  visit_.assign(n, 0);
  closed_.assign(n, 0);
  heap_.reserve(std::max<std::size_t>(64, map.edges().size()));
}

float RouteFinder::heuristic(std::uint32_t node, std::uint32_t goal) const {
  const auto& a = map_->nodes()[node];
  const auto& b = map_->nodes()[goal];
  return std::hypot(a.u_m - b.u_m, a.v_m - b.v_m) * map_->min_cost_per_m();
}

// A binary min-heap on f; duplicates are allowed and skipped when popped (lazy deletion),
// which is simpler and faster here than a decrease-key heap.
void RouteFinder::push(HeapItem item) {
  heap_.push_back(item);
  std::push_heap(heap_.begin(), heap_.end(), [](const HeapItem& a, const HeapItem& b) { return a.f > b.f; });
}

RouteFinder::HeapItem RouteFinder::pop() {
  std::pop_heap(heap_.begin(), heap_.end(), [](const HeapItem& a, const HeapItem& b) { return a.f > b.f; });
  HeapItem top = heap_.back();
  heap_.pop_back();
  return top;
}

Status RouteFinder::find(std::uint32_t from, std::uint32_t to, Route& out) {
  const auto n = map_->nodes().size();
  if (from >= n || to >= n)
    return make_error(map_->name() + ": route from node " + std::to_string(from) + " to node " + std::to_string(to) +
                      ": node out of range");
  if (++stamp_ == 0) {  // wrapped: reset stamps once every 4 billion searches
    std::fill(visit_.begin(), visit_.end(), 0);
    stamp_ = 1;
  }
  heap_.clear();
  visit_[from] = stamp_;
  g_[from] = 0.0f;
  parent_[from] = kNone;
  closed_[from] = 0;
  push({heuristic(from, to), from});
  while (!heap_.empty()) {
    const HeapItem top = pop();
    const std::uint32_t u = top.node;
    if (closed_[u]) continue;
    closed_[u] = 1;
    if (u == to) {
      build_route(from, to, out);
      return {};
    }
    for (const EdgeRecord& e : map_->edges_of(u)) {
      const float g = g_[u] + e.cost;
      if (visit_[e.to] != stamp_) {
        visit_[e.to] = stamp_;
        closed_[e.to] = 0;
      } else if (closed_[e.to] || g >= g_[e.to]) {
        continue;
      }
      g_[e.to] = g;
      parent_[e.to] = u;
      push({g + heuristic(e.to, to), e.to});
    }
  }
  return make_error(map_->name() + ": no route from node " + std::to_string(from) + " to node " + std::to_string(to));
}

void RouteFinder::build_route(std::uint32_t from, std::uint32_t to, Route& out) const {
  out.nodes.clear();
  out.length_m = 0.0f;
  out.cost = g_[to];
  for (std::uint32_t v = to;; v = parent_[v]) {
    out.nodes.push_back(v);
    if (v == from) break;
  }
  std::reverse(out.nodes.begin(), out.nodes.end());
  for (std::size_t i = 1; i < out.nodes.size(); ++i) {
    const auto& a = map_->nodes()[out.nodes[i - 1]];
    const auto& b = map_->nodes()[out.nodes[i]];
    out.length_m += std::hypot(b.u_m - a.u_m, b.v_m - a.v_m);
  }
}

}  // namespace kiosk::map
