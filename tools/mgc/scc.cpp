// Iterative Tarjan SCC, largest component, reachability.
#include "mgc/scc.hpp"

#include <algorithm>
#include <limits>

namespace kiosk::mgc {

Components strongly_connected_components(const CsrGraph& g) {
  constexpr std::uint32_t kUnvisited = std::numeric_limits<std::uint32_t>::max();
  const std::uint32_t n = g.node_count();
  Components out;
  out.component.assign(n, kUnvisited);
  std::vector<std::uint32_t> index(n, kUnvisited), low(n, 0), stack;
  std::vector<char> on_stack(n, 0);
  struct Frame {
    std::uint32_t node;
    std::uint32_t next_edge;
  };
  std::vector<Frame> call;
  std::uint32_t counter = 0;
  for (std::uint32_t root = 0; root < n; ++root) {
    if (index[root] != kUnvisited) continue;
    call.push_back({root, g.offsets[root]});
    index[root] = low[root] = counter++;
    stack.push_back(root);
    on_stack[root] = 1;
    while (!call.empty()) {
      Frame& f = call.back();
      const std::uint32_t v = f.node;
      if (f.next_edge < g.offsets[v + 1]) {
        const std::uint32_t w = g.targets[f.next_edge++];
        if (index[w] == kUnvisited) {  // "recurse"
          index[w] = low[w] = counter++;
          stack.push_back(w);
          on_stack[w] = 1;
          call.push_back({w, g.offsets[w]});
        } else if (on_stack[w]) {
          low[v] = std::min(low[v], index[w]);
        }
        continue;
      }
      if (low[v] == index[v]) {  // v roots a component: pop it
        std::uint32_t w;
        do {
          w = stack.back();
          stack.pop_back();
          on_stack[w] = 0;
          out.component[w] = out.count;
        } while (w != v);
        ++out.count;
      }
      call.pop_back();
      if (!call.empty()) {  // "return" to the caller
        const std::uint32_t parent = call.back().node;
        low[parent] = std::min(low[parent], low[v]);
      }
    }
  }
  return out;
}

std::vector<char> largest_component_mask(const CsrGraph& g) {
  const Components c = strongly_connected_components(g);
  std::vector<std::uint32_t> size(c.count, 0);
  for (std::uint32_t id : c.component) ++size[id];
  std::uint32_t best = 0;
  bool have = false;
  for (std::uint32_t v = 0; v < g.node_count(); ++v) {  // first node of each component decides ties
    const std::uint32_t id = c.component[v];
    if (!have || size[id] > size[best]) best = id, have = true;
  }
  std::vector<char> mask(g.node_count(), 0);
  for (std::uint32_t v = 0; v < g.node_count(); ++v) mask[v] = have && c.component[v] == best;
  return mask;
}

std::vector<char> reachable(const CsrGraph& g, std::uint32_t start, bool reverse, const std::vector<char>& mask) {
  const std::uint32_t n = g.node_count();
  CsrGraph rev;
  const CsrGraph* graph = &g;
  if (reverse) {
    rev.offsets.assign(n + 1, 0);
    for (std::uint32_t t : g.targets) ++rev.offsets[t + 1];
    for (std::uint32_t v = 0; v < n; ++v) rev.offsets[v + 1] += rev.offsets[v];
    rev.targets.resize(g.targets.size());
    std::vector<std::uint32_t> fill(rev.offsets.begin(), rev.offsets.end() - 1);
    for (std::uint32_t v = 0; v < n; ++v)
      for (std::uint32_t e = g.offsets[v]; e < g.offsets[v + 1]; ++e) rev.targets[fill[g.targets[e]]++] = v;
    graph = &rev;
  }
  std::vector<char> seen(n, 0);
  if (start >= n || (!mask.empty() && !mask[start])) return seen;
  std::vector<std::uint32_t> todo{start};
  seen[start] = 1;
  while (!todo.empty()) {
    const std::uint32_t v = todo.back();
    todo.pop_back();
    for (std::uint32_t e = graph->offsets[v]; e < graph->offsets[v + 1]; ++e) {
      const std::uint32_t w = graph->targets[e];
      if (seen[w] || (!mask.empty() && !mask[w])) continue;
      seen[w] = 1;
      todo.push_back(w);
    }
  }
  return seen;
}

}  // namespace kiosk::mgc
