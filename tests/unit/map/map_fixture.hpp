// Small maps built in code for the map tests: nodes on a 110 m × 80 m extent that lands on the
// default board at exactly 1 cm per metre (u = 0.05 + x / 100, v = 0.05 + y / 100).
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "map/map_view.hpp"
#include "mapc/compile.hpp"
#include "mapc/map_source.hpp"

namespace kiosk::map::testing {

using mapsrc::MapSource;
using mapsrc::Vec2d;

struct EdgeSpec {
  std::string a, b;
  PathKind kind = PathKind::footway;
};

inline std::uint32_t node_index(const MapSource& s, const std::string& id) {
  for (std::uint32_t i = 0; i < s.nodes.size(); ++i)
    if (s.nodes[i].id == id) return i;
  ADD_FAILURE() << "no node " << id;
  return 0;
}

inline MapSource make_source(const std::vector<std::pair<std::string, Vec2d>>& nodes,
                             const std::vector<EdgeSpec>& edges, const std::string& here) {
  MapSource s;
  s.name = "test.toml";
  s.placement.extent_min = Vec2d{0, 0};
  s.placement.extent_max = Vec2d{110, 80};
  for (const auto& [id, at] : nodes) s.nodes.push_back({id, at});
  for (const auto& e : edges) s.edges.push_back({node_index(s, e.a), node_index(s, e.b), e.kind});
  s.here = node_index(s, here);
  return s;
}

inline void add_destination(MapSource& s, const std::string& id, const std::string& node, const std::string& en,
                            const std::string& ja, std::vector<std::string> aliases = {}) {
  mapsrc::SourceDestination d;
  d.id = id;
  d.name_en = en;
  d.name_ja = ja;
  d.aliases = std::move(aliases);
  d.node = node_index(s, node);
  s.destinations.push_back(std::move(d));
}

// Owns the blob bytes; the view points into them (a moved vector keeps its buffer).
struct TestMap {
  std::vector<std::byte> blob;
  MapView view;
};

inline TestMap compile_or_fail(const MapSource& s) {
  TestMap t;
  auto compiled = mapsrc::compile_map(s);
  if (!compiled) {
    ADD_FAILURE() << compiled.error().message;
    return t;
  }
  t.blob = std::move(compiled->blob);
  auto view = MapView::open(t.blob, "test.blob");
  if (!view) {
    ADD_FAILURE() << view.error().message;
    return t;
  }
  t.view = std::move(*view);
  return t;
}

}  // namespace kiosk::map::testing
