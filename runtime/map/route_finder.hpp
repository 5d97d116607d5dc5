// RouteFinder: A* over the map's path network with a straight-line heuristic (board metres,
// scaled by the map's smallest cost per metre so it never overestimates). All working memory
// (scores, parents, the open heap) is sized once per map and reused, so a search allocates
// nothing after the first one on a map, and the result goes into a caller-owned Route.
#pragma once

#include <cstdint>
#include <vector>

#include "core/result.hpp"
#include "map/map_view.hpp"

namespace kiosk::map {

struct Route {
  std::vector<std::uint32_t> nodes;  // from the start node to the goal node, inclusive
  float length_m = 0.0f;             // along the path on the board, metres
  float cost = 0.0f;                 // search cost (length weighted by path kind)
};

class RouteFinder {
 public:
  explicit RouteFinder(const MapView& map);

  // Shortest path by cost. Fails (naming both nodes) when either is out of range or the goal
  // cannot be reached. `out` is overwritten; its capacity is reused.
  Status find(std::uint32_t from_node, std::uint32_t to_node, Route& out);

 private:
  struct HeapItem {
    float f;  // cost so far + heuristic
    std::uint32_t node;
  };
  float heuristic(std::uint32_t node, std::uint32_t goal) const;
  void push(HeapItem item);
  HeapItem pop();
  void build_route(std::uint32_t from, std::uint32_t to, Route& out) const;

  const MapView* map_;
  std::vector<float> g_;  // best known cost per node (valid when visit_ matches)
  std::vector<std::uint32_t> parent_;
  std::vector<std::uint32_t> visit_;  // search stamp: avoids clearing g_ per search
  std::vector<std::uint8_t> closed_;  // 1 when expanded in the current search
  std::vector<HeapItem> heap_;
  std::uint32_t stamp_ = 0;
};

}  // namespace kiosk::map
