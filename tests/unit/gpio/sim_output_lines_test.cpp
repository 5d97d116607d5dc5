// The sim board's output lines: changes recorded in time order, repeats not recorded, the
// record bounded.
#include <gtest/gtest.h>

#include <array>

#include "hal/sim/sim_output_lines.hpp"

namespace kiosk::hal::sim {
namespace {

const std::array<std::string, 2> kNames{"backlight:select", "listening"};

TEST(SimOutputLines, RecordsEachChangeOnceWithItsTime) {
  SimOutputLines lines(kNames);
  ASSERT_TRUE(lines.set(1, true, 100).ok());
  ASSERT_TRUE(lines.set(1, true, 150).ok());  // already on: nothing
  ASSERT_TRUE(lines.set(0, true, 200).ok());
  ASSERT_TRUE(lines.set(1, false, 400).ok());
  ASSERT_EQ(lines.changes().size(), 3u);
  EXPECT_EQ(lines.changes()[0].at_ns, 100);
  EXPECT_EQ(lines.changes()[2].line, 1);
  EXPECT_FALSE(lines.changes()[2].on);
  EXPECT_TRUE(lines.level(0));
  EXPECT_FALSE(lines.level(1));
  EXPECT_EQ(lines.on_time_ns(1, 1000), 300);
  EXPECT_EQ(lines.on_time_ns(0, 1000), 800);
}

TEST(SimOutputLines, AnUnknownLineIsAnError) {
  SimOutputLines lines(kNames);
  EXPECT_FALSE(lines.set(2, true, 0).ok());
}

TEST(SimOutputLines, ChangesPastTheCapacityAreCountedNotStored) {
  SimOutputLines lines(kNames, 2);
  for (int i = 0; i < 5; ++i) ASSERT_TRUE(lines.set(0, i % 2 == 0, i).ok());
  EXPECT_EQ(lines.changes().size(), 2u);
  EXPECT_EQ(lines.changes_dropped(), 3u);
  EXPECT_TRUE(lines.level(0)) << "the level is kept even when the record is full";
}

}  // namespace
}  // namespace kiosk::hal::sim
