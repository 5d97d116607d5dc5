// SimInputLines: presses and levels become raw edges with chatter; poll never hands out an
// edge from the future; unknown line names are an error naming the scenario line.
#include <gtest/gtest.h>

#include <array>
#include <string>
#include <vector>

#include "hal/sim/sim_input_lines.hpp"

namespace kiosk::hal::sim {
namespace {

const std::vector<std::string> kLines{"up", "down", "select", "back", "talk", "presence"};

Scenario press_scenario() {
  Scenario s;
  s.source_name = "s.toml";
  LinePress p;
  p.at_s = 1.0;
  p.line = "down";
  p.hold_s = 0.12;
  p.chatter = 2;
  p.chatter_ms = 1.5;
  s.presses.push_back(p);
  LineLevel l;
  l.at_s = 0.5;
  l.line = "presence";
  s.levels.push_back(l);
  return s;
}

TEST(SimInputLines, PressMakesChatterAtBothEdges) {
  auto lines = SimInputLines::create(press_scenario(), kLines);
  ASSERT_TRUE(lines) << lines.error().message;
  const auto edges = (*lines)->edges();
  ASSERT_EQ(edges.size(), 1u + 2 * (1 + 2 * 2));
  EXPECT_EQ(edges[0].line, 5);  // presence at 0.5 s
  EXPECT_TRUE(edges[0].active);
  const std::int64_t press_ns = 1'000'000'000, release_ns = 1'120'000'000, bounce_ns = 1'500'000;
  const std::array<std::pair<std::int64_t, bool>, 10> expected{{{press_ns, true},
                                                                {press_ns + bounce_ns, false},
                                                                {press_ns + 2 * bounce_ns, true},
                                                                {press_ns + 3 * bounce_ns, false},
                                                                {press_ns + 4 * bounce_ns, true},
                                                                {release_ns, false},
                                                                {release_ns + bounce_ns, true},
                                                                {release_ns + 2 * bounce_ns, false},
                                                                {release_ns + 3 * bounce_ns, true},
                                                                {release_ns + 4 * bounce_ns, false}}};
  for (std::size_t k = 0; k < expected.size(); ++k) {
    EXPECT_EQ(edges[k + 1].line, 1) << k;
    EXPECT_EQ(edges[k + 1].timestamp_ns, expected[k].first) << k;
    EXPECT_EQ(edges[k + 1].active, expected[k].second) << k;
  }
}

TEST(SimInputLines, PollNeverReturnsFutureEdgesAndKeepsWhatDoesNotFit) {
  auto lines = SimInputLines::create(press_scenario(), kLines);
  ASSERT_TRUE(lines);
  std::array<LineEvent, 3> out{};
  EXPECT_EQ(*(*lines)->poll(400'000'000, out), 0u);
  EXPECT_EQ(*(*lines)->poll(500'000'000, out), 1u);  // an edge exactly at now is due
  std::size_t total = 1;
  std::int64_t last_ns = 0;
  for (std::int64_t now_ns = 999'000'000; now_ns < 1'200'000'000; now_ns += 700'000) {
    auto n = (*lines)->poll(now_ns, out);
    ASSERT_TRUE(n);
    for (std::size_t k = 0; k < *n; ++k) {
      EXPECT_LE(out[k].timestamp_ns, now_ns);
      EXPECT_GE(out[k].timestamp_ns, last_ns);
      last_ns = out[k].timestamp_ns;
    }
    total += *n;
  }
  EXPECT_EQ(total, 11u);
  EXPECT_EQ(*(*lines)->poll(1'000'000'000'000, out), 0u);
}

TEST(SimInputLines, SmallOutputBufferGetsTheRestNextTime) {
  auto lines = SimInputLines::create(press_scenario(), kLines);
  ASSERT_TRUE(lines);
  std::array<LineEvent, 4> out{};
  EXPECT_EQ(*(*lines)->poll(2'000'000'000, out), 4u);
  EXPECT_EQ(*(*lines)->poll(2'000'000'000, out), 4u);
  EXPECT_EQ(*(*lines)->poll(2'000'000'000, out), 3u);
}

TEST(SimInputLines, LevelSetTwiceMakesOneEdge) {
  Scenario s;
  s.levels = {{1.0, "presence", true}, {2.0, "presence", true}, {3.0, "presence", false}};
  auto lines = SimInputLines::create(s, kLines);
  ASSERT_TRUE(lines);
  EXPECT_EQ((*lines)->edges().size(), 2u);
}

TEST(SimInputLines, UnknownLineNamesTheScenarioLine) {
  Scenario s = press_scenario();
  s.presses[0].line = "dwn";
  s.presses[0].source_line = 12;
  auto lines = SimInputLines::create(s, kLines);
  ASSERT_FALSE(lines);
  EXPECT_EQ(lines.error().message,
            "s.toml:12: press.line: unknown line \"dwn\" (the board has: up, down, select, back, talk, presence)");
}

TEST(SimInputLines, NamesAreTheBoardLines) {
  auto lines = SimInputLines::create(Scenario{}, kLines);
  ASSERT_TRUE(lines);
  ASSERT_EQ((*lines)->names().size(), kLines.size());
  EXPECT_EQ((*lines)->names()[2], "select");
}

}  // namespace
}  // namespace kiosk::hal::sim
