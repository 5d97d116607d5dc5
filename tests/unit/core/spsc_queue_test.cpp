#include "core/spsc_queue.hpp"

#include <gtest/gtest.h>

#include <thread>

namespace kiosk {
namespace {

TEST(SpscQueue, FullAndEmptyAreRefused) {
  SpscQueue<int, 4> q;
  EXPECT_FALSE(q.pop());
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(q.push(i));
  EXPECT_FALSE(q.push(99));
  for (int i = 0; i < 4; ++i) {
    auto v = q.pop();
    ASSERT_TRUE(v);
    EXPECT_EQ(*v, i);
  }
  EXPECT_EQ(q.size(), 0u);
}

TEST(SpscQueue, TwoThreadsPassEveryItemInOrder) {
  SpscQueue<std::uint64_t, 64> q;
  constexpr std::uint64_t kItems = 200000;
  std::thread producer([&] {
    for (std::uint64_t i = 0; i < kItems;)
      if (q.push(i)) ++i;
  });
  std::uint64_t expected = 0;
  while (expected < kItems)
    if (auto v = q.pop()) {
      ASSERT_EQ(*v, expected);
      ++expected;
    }
  producer.join();
  EXPECT_EQ(q.size(), 0u);
}

}  // namespace
}  // namespace kiosk
