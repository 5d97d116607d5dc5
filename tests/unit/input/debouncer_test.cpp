#include "input/debouncer.hpp"

#include <gtest/gtest.h>

#include <array>
#include <vector>

namespace kiosk::input {
namespace {

constexpr std::int64_t kMs = 1'000'000;

std::vector<LineEvent> poll_all(Debouncer& d, std::int64_t now_ns) {
  std::array<LineEvent, 8> out{};
  std::size_t n = d.poll(now_ns, out);
  return {out.begin(), out.begin() + static_cast<std::ptrdiff_t>(n)};
}

TEST(Debouncer, ChatteringPressGivesOnePressAndOneRelease) {
  const std::array<std::int64_t, 1> debounce{20 * kMs};
  Debouncer d(debounce);
  // Press at 100 ms with bounces 1.5 ms apart, release at 220 ms with bounces; edges are
  // pushed as a backend hands them out (those up to now), as the appliance does.
  auto push = [&](std::vector<std::pair<double, bool>> edges) {
    for (auto [t, level] : edges) d.push({static_cast<std::int64_t>(t * kMs), 0, level});
  };
  push({{100, true}, {101.5, false}, {103, true}, {104.5, false}, {106, true}});
  EXPECT_TRUE(poll_all(d, 110 * kMs).empty()) << "not stable for 20 ms yet";
  auto press = poll_all(d, 126 * kMs);
  ASSERT_EQ(press.size(), 1u);
  EXPECT_TRUE(press[0].active);
  EXPECT_EQ(press[0].timestamp_ns, 106 * kMs);
  EXPECT_TRUE(poll_all(d, 200 * kMs).empty());
  push({{220, false}, {221.5, true}, {223, false}});
  auto release = poll_all(d, 300 * kMs);
  ASSERT_EQ(release.size(), 1u);
  EXPECT_FALSE(release[0].active);
  EXPECT_EQ(release[0].timestamp_ns, 223 * kMs);
  EXPECT_TRUE(poll_all(d, 400 * kMs).empty());
}

TEST(Debouncer, AGlitchShorterThanTheDebounceTimeIsIgnored) {
  const std::array<std::int64_t, 1> debounce{20 * kMs};
  Debouncer d(debounce);
  d.push({10 * kMs, 0, true});
  d.push({15 * kMs, 0, false});
  EXPECT_TRUE(poll_all(d, 100 * kMs).empty());
  EXPECT_FALSE(d.stable_level(0));
}

TEST(Debouncer, EachLineHasItsOwnTime) {
  const std::array<std::int64_t, 2> debounce{20 * kMs, 200 * kMs};  // a button and the presence line
  Debouncer d(debounce);
  d.push({0, 0, true});
  d.push({0, 1, true});
  auto first = poll_all(d, 50 * kMs);
  ASSERT_EQ(first.size(), 1u);
  EXPECT_EQ(first[0].line, 0);
  auto second = poll_all(d, 250 * kMs);
  ASSERT_EQ(second.size(), 1u);
  EXPECT_EQ(second[0].line, 1);
  EXPECT_TRUE(d.stable_level(1));
}

TEST(Debouncer, UnknownLinesAndRepeatedLevelsAreIgnored) {
  const std::array<std::int64_t, 1> debounce{5 * kMs};
  Debouncer d(debounce);
  d.push({0, 7, true});
  d.push({0, 0, false});  // already inactive: no edge
  EXPECT_TRUE(poll_all(d, 100 * kMs).empty());
}

}  // namespace
}  // namespace kiosk::input
