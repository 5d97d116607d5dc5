// Strongly connected components by Tarjan's algorithm with an explicit stack (no recursion: a
// 12,000-frame chain would overflow the call stack), over a CSR graph.
#pragma once

#include <cstdint>
#include <vector>

namespace kiosk::mgc {

struct CsrGraph {
  std::vector<std::uint32_t> offsets;  // node_count + 1
  std::vector<std::uint32_t> targets;
  std::uint32_t node_count() const { return offsets.empty() ? 0 : static_cast<std::uint32_t>(offsets.size() - 1); }
};

// Component id per node (0-based, in Tarjan's completion order) and the number of components.
struct Components {
  std::vector<std::uint32_t> component;
  std::uint32_t count = 0;
};

Components strongly_connected_components(const CsrGraph& graph);

// Nodes of the largest component (ties: the one holding the lowest node), as a mask.
std::vector<char> largest_component_mask(const CsrGraph& graph);

// Nodes reachable from `start` following edges forward (reverse = against them), restricted
// to `mask` (empty mask = all nodes).
std::vector<char> reachable(const CsrGraph& graph, std::uint32_t start, bool reverse,
                            const std::vector<char>& mask = {});

}  // namespace kiosk::mgc
