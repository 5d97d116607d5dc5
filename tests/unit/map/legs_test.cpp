#include "map/legs.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "map_fixture.hpp"

namespace kiosk::map::testing {
namespace {

// Builds a map of one path through the given points (p0 ... pn) and returns the legs from p0
// to pn.
std::vector<Leg> legs_along(const std::vector<Vec2d>& points, LegOptions options = {}) {
  std::vector<std::pair<std::string, Vec2d>> nodes;
  std::vector<EdgeSpec> edges;
  for (std::size_t i = 0; i < points.size(); ++i) {
    nodes.push_back({"p" + std::to_string(i), points[i]});
    if (i > 0) edges.push_back({"p" + std::to_string(i - 1), "p" + std::to_string(i)});
  }
  auto s = make_source(nodes, edges, "p0");
  add_destination(s, "end", "p" + std::to_string(points.size() - 1), "The End", "終点");
  auto m = compile_or_fail(s);
  RouteFinder finder(m.view);
  Route r;
  EXPECT_TRUE(finder.find(0, std::uint32_t(points.size() - 1), r).ok());
  LegBuilder builder(options);
  std::vector<Leg> legs;
  EXPECT_TRUE(builder.build(m.view, r, kNone, 0, legs).ok());
  return legs;
}

TEST(Legs, CollinearNodesMergeIntoOneLeg) {
  auto legs = legs_along({{10, 10}, {20, 10}, {30, 10}, {40, 10.2}, {60, 10}});
  ASSERT_EQ(legs.size(), 1u);
  EXPECT_EQ(legs[0].turn, Turn::arrive);
  EXPECT_NEAR(legs[0].start_m.x_m, 0.15f, 1e-4f);
  EXPECT_NEAR(legs[0].end_m.x_m, 0.65f, 1e-4f);
}

TEST(Legs, LieOnTheBoardPlaneInTheWorldFrame) {
  auto legs = legs_along({{10, 10}, {60, 10}});
  ASSERT_EQ(legs.size(), 1u);
  EXPECT_EQ(legs[0].start_m.z_m, 0.0f);
  EXPECT_NEAR(legs[0].start_m.y_m, 0.9f + 0.15f, 1e-4f);  // lower edge 0.9 m + v
}

TEST(Legs, LeftTurnIsCounterclockwiseOnTheBoard) {
  auto legs = legs_along({{10, 10}, {50, 10}, {50, 50}});
  ASSERT_EQ(legs.size(), 2u);
  EXPECT_EQ(legs[0].turn, Turn::left);
  EXPECT_NEAR(legs[0].turn_deg, 90.0f, 1e-3f);
  EXPECT_EQ(legs[1].turn, Turn::arrive);
  auto right = legs_along({{10, 50}, {50, 50}, {50, 10}});
  ASSERT_EQ(right.size(), 2u);
  EXPECT_EQ(right[0].turn, Turn::right);
}

TEST(Legs, ShortJogIsMergedIntoItsNeighbour) {
  // A 2 m sidestep (2 cm on the board, under the 3 cm minimum) in a long straight walk.
  auto legs = legs_along({{10, 10}, {50, 10}, {50, 12}, {100, 12}});
  ASSERT_EQ(legs.size(), 1u);
  EXPECT_NEAR(legs[0].length_m, 0.92f, 1e-3f);
}

TEST(Legs, GentleCurveAccumulatesIntoATurn) {
  // A quarter circle in 10° steps: no single bend passes 30°, the whole does.
  std::vector<Vec2d> arc;
  for (int deg = 0; deg <= 90; deg += 10) {
    const double a = deg * 3.14159265358979 / 180.0;
    arc.push_back({10 + 60 * std::sin(a), 70 - 60 * std::cos(a) - 50 + 50});
  }
  auto legs = legs_along(arc);
  EXPECT_GE(legs.size(), 2u);
  for (std::size_t i = 0; i + 1 < legs.size(); ++i)
    EXPECT_TRUE(legs[i].turn == Turn::left || legs[i].turn == Turn::slight_left) << turn_name(legs[i].turn);
}

TEST(Legs, LengthsAddUpToTheRoute) {
  auto legs = legs_along({{10, 10}, {50, 10}, {50, 50}, {90, 50}, {90, 70}});
  ASSERT_EQ(legs.size(), 4u);
  float sum = 0;
  for (const auto& l : legs) sum += l.length_m;
  EXPECT_NEAR(sum, 0.40f + 0.40f + 0.40f + 0.20f, 1e-4f);
}

TEST(Legs, SentencesNameTheTurnAndTheDestination) {
  auto legs = legs_along({{10, 10}, {50, 10}, {50, 50}});
  ASSERT_EQ(legs.size(), 2u);
  EXPECT_EQ(legs[0].text_en, "From here, go straight for about 40 m, then turn left.");
  EXPECT_EQ(legs[0].text_ja, "まっすぐ約40メートル進み、左に曲がります。");
  EXPECT_EQ(legs[1].text_en, "Go straight for about 40 m, and The End is in front of you.");
  EXPECT_EQ(legs[1].text_ja, "まっすぐ約40メートル進むと、終点に着きます。");
}

TEST(Legs, TurnNamesTheNearbyLandmark) {
  auto s = make_source({{"a", {10, 10}}, {"b", {50, 10}}, {"c", {50, 50}}, {"lib", {70, 10}}},
                       {{"a", "b"}, {"b", "c"}, {"b", "lib"}}, "a");
  add_destination(s, "library", "lib", "the Library", "図書館");
  add_destination(s, "hall", "c", "Hall", "講堂");
  s.destinations[0].outline = {{52, 2}, {80, 2}, {80, 8}, {52, 8}};  // 2 m from b
  auto m = compile_or_fail(s);
  RouteFinder finder(m.view);
  Route r;
  ASSERT_TRUE(finder.find(0, 2, r).ok());
  LegBuilder builder;
  std::vector<Leg> legs;
  ASSERT_TRUE(builder.build(m.view, r, kNone, 1, legs).ok());
  ASSERT_EQ(legs.size(), 2u);
  EXPECT_EQ(legs[0].landmark, 0u);
  EXPECT_EQ(legs[0].text_en, "From here, go straight for about 40 m past the Library, then turn left.");
  EXPECT_EQ(legs[0].text_ja, "まっすぐ約40メートル進み、図書館のところで左に曲がります。");
}

}  // namespace
}  // namespace kiosk::map::testing
