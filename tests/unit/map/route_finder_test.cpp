#include "map/route_finder.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "map_fixture.hpp"

namespace kiosk::map::testing {
namespace {

// A 40 m square a-b-c-d with a diagonal a-c (56.6 m) and a detour a-e-c.
MapSource square() {
  return make_source({{"a", {10, 10}}, {"b", {50, 10}}, {"c", {50, 50}}, {"d", {10, 50}}, {"e", {90, 10}}},
                     {{"a", "b"}, {"b", "c"}, {"c", "d"}, {"d", "a"}, {"a", "c"}, {"a", "e"}, {"e", "c"}}, "a");
}

TEST(RouteFinder, TakesTheDiagonalWhenItIsShortest) {
  auto s = square();
  auto m = compile_or_fail(s);
  RouteFinder finder(m.view);
  Route r;
  ASSERT_TRUE(finder.find(node_index(s, "a"), node_index(s, "c"), r).ok());
  EXPECT_EQ(r.nodes, (std::vector<std::uint32_t>{node_index(s, "a"), node_index(s, "c")}));
  EXPECT_NEAR(r.length_m, 0.4f * std::sqrt(2.0f), 1e-4f);  // 1 cm per map metre
}

TEST(RouteFinder, AvoidsWeightedStepsWhenTheDetourIsCheaper) {
  // a-c diagonal as steps (weight 1.5: cost 84.9 m) loses to a-b-c (80 m) but wins at 1.3.
  auto s = make_source({{"a", {10, 10}}, {"b", {50, 10}}, {"c", {50, 50}}},
                       {{"a", "b"}, {"b", "c"}, {"a", "c", PathKind::steps}}, "a");
  {
    auto m = compile_or_fail(s);
    RouteFinder finder(m.view);
    Route r;
    ASSERT_TRUE(finder.find(0, 2, r).ok());
    EXPECT_EQ(r.nodes.size(), 3u);
  }
  s.weights[std::uint32_t(PathKind::steps)] = 1.3;
  auto m = compile_or_fail(s);
  RouteFinder finder(m.view);
  Route r;
  ASSERT_TRUE(finder.find(0, 2, r).ok());
  EXPECT_EQ(r.nodes.size(), 2u);
}

TEST(RouteFinder, MatchesHandComputedShortestPathOnAGrid) {
  // 3 × 3 grid, 20 m spacing, the centre node removed: corner to opposite corner is 80 m.
  std::vector<std::pair<std::string, Vec2d>> nodes;
  std::vector<EdgeSpec> edges;
  auto id = [](int i, int j) { return "n" + std::to_string(i) + std::to_string(j); };
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (!(i == 1 && j == 1)) nodes.push_back({id(i, j), {10.0 + 20 * i, 10.0 + 20 * j}});
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      if (i == 1 && j == 1) continue;
      if (i + 1 < 3 && !(i + 1 == 1 && j == 1)) edges.push_back({id(i, j), id(i + 1, j)});
      if (j + 1 < 3 && !(i == 1 && j + 1 == 1)) edges.push_back({id(i, j), id(i, j + 1)});
    }
  auto s = make_source(nodes, edges, "n00");
  auto m = compile_or_fail(s);
  RouteFinder finder(m.view);
  Route r;
  ASSERT_TRUE(finder.find(node_index(s, "n00"), node_index(s, "n22"), r).ok());
  EXPECT_NEAR(r.length_m, 0.80f, 1e-4f);
  EXPECT_EQ(r.nodes.size(), 5u);
}

TEST(RouteFinder, ReusedFinderGivesTheSameRouteAgain) {
  auto s = square();
  auto m = compile_or_fail(s);
  RouteFinder finder(m.view);
  Route first, again;
  ASSERT_TRUE(finder.find(node_index(s, "d"), node_index(s, "e"), first).ok());
  ASSERT_TRUE(finder.find(node_index(s, "b"), node_index(s, "d"), again).ok());
  ASSERT_TRUE(finder.find(node_index(s, "d"), node_index(s, "e"), again).ok());
  EXPECT_EQ(first.nodes, again.nodes);
  EXPECT_FLOAT_EQ(first.length_m, again.length_m);
}

TEST(RouteFinder, RouteToItselfIsOneNode) {
  auto m = compile_or_fail(square());
  RouteFinder finder(m.view);
  Route r;
  ASSERT_TRUE(finder.find(1, 1, r).ok());
  EXPECT_EQ(r.nodes.size(), 1u);
  EXPECT_EQ(r.length_m, 0.0f);
}

TEST(RouteFinder, RefusesNodesOutOfRange) {
  auto m = compile_or_fail(square());
  RouteFinder finder(m.view);
  Route r;
  auto s = finder.find(0, 99, r);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("out of range"), std::string::npos);
}

}  // namespace
}  // namespace kiosk::map::testing
