#include "core/spsc_queue.hpp"

#include <gtest/gtest.h>

#include <thread>

namespace kiosk {
namespace {

TEST(SpscQueue, FullAndEmptyAreRefused) {
  SpscQueue<int, 4> q;
  int v = 0;
  EXPECT_FALSE(q.try_pop(v));
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(q.try_push(i));
  EXPECT_FALSE(q.try_push(99));
  for (int i = 0; i < 4; ++i) {
    ASSERT_TRUE(q.try_pop(v));
    EXPECT_EQ(v, i);
  }
  EXPECT_TRUE(q.empty());
}

TEST(SpscQueue, TwoThreadsPassEveryItemInOrder) {
  SpscQueue<std::uint64_t, 64> q;
  constexpr std::uint64_t kItems = 200000;
  std::thread producer([&] {
    for (std::uint64_t i = 0; i < kItems;)
      if (q.try_push(i)) ++i;
  });
  std::uint64_t expected = 0, v = 0;
  while (expected < kItems)
    if (q.try_pop(v)) {
      ASSERT_EQ(v, expected);
      ++expected;
    }
  producer.join();
  EXPECT_TRUE(q.empty());
}

}  // namespace
}  // namespace kiosk
