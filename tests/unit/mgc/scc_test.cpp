// Iterative Tarjan and pruning to the largest strongly connected component.
#include <gtest/gtest.h>

#include "mgc/compile.hpp"
#include "mgc/scc.hpp"
#include "tiny_set.hpp"

namespace kiosk::mgc {
namespace {

CsrGraph graph_of(std::uint32_t n, const std::vector<std::pair<std::uint32_t, std::uint32_t>>& edges) {
  CsrGraph g;
  g.offsets.assign(n + 1, 0);
  for (auto [a, b] : edges) ++g.offsets[a + 1];
  for (std::uint32_t v = 0; v < n; ++v) g.offsets[v + 1] += g.offsets[v];
  g.targets.resize(edges.size());
  std::vector<std::uint32_t> fill(g.offsets.begin(), g.offsets.end() - 1);
  for (auto [a, b] : edges) g.targets[fill[a]++] = b;
  return g;
}

TEST(Scc, PrunesADeadEndAndAnUnreachableStart) {
  // 0 -> 1 -> 2 -> 0 is a cycle; 2 -> 3 -> 4 dead-ends; 5 -> 0 cannot be reached.
  const CsrGraph g = graph_of(6, {{0, 1}, {1, 2}, {2, 0}, {2, 3}, {3, 4}, {5, 0}});
  const auto mask = largest_component_mask(g);
  EXPECT_EQ(mask, (std::vector<char>{1, 1, 1, 0, 0, 0}));
}

TEST(Scc, LongChainDoesNotOverflowTheStack) {
  const std::uint32_t n = 500000;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
  for (std::uint32_t v = 0; v + 1 < n; ++v) edges.push_back({v, v + 1});
  edges.push_back({n - 1, 0});
  const auto c = strongly_connected_components(graph_of(n, edges));
  EXPECT_EQ(c.count, 1u);
}

TEST(Scc, EveryFrameOfAPrunedStateReachesEveryOther) {
  static Clip a, b, c;
  a = testing::arm_clip(testing::smooth_frames(150, 0));
  b = testing::arm_clip(testing::smooth_frames(150, 1.7f));
  c = testing::arm_clip(testing::smooth_frames(150, 3.1f));
  MotionSet set = testing::empty_set();
  testing::add_take(set, "a", a);
  testing::add_take(set, "b", b);
  testing::add_take(set, "c", c);
  auto compiled = compile(set, CompileOptions{});
  ASSERT_TRUE(compiled.ok()) << compiled.error().message;
  const StateResult& s = compiled->states[0];
  ASSERT_GT(s.graph.kept_frames, 0u);
  std::vector<std::uint32_t> frames(set.frame_count());
  for (std::uint32_t f = 0; f < set.frame_count(); ++f) frames[f] = f;
  const StatePoses poses = state_poses(set, world_joint_positions(set), frames, std::vector<double>(4, 1.0));
  const CsrGraph g = build_graph(poses, s.graph.kept);
  std::uint32_t start = 0;
  while (!s.graph.in_graph[start]) ++start;
  const auto forward = reachable(g, start, false, s.graph.in_graph);
  const auto backward = reachable(g, start, true, s.graph.in_graph);
  for (std::uint32_t v = 0; v < g.node_count(); ++v)
    if (s.graph.in_graph[v]) {
      EXPECT_TRUE(forward[v] && backward[v]) << "frame " << v;
    }
}

}  // namespace
}  // namespace kiosk::mgc
