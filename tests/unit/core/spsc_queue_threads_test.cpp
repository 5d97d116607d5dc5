#include "core/spsc_queue.hpp"

#include <gtest/gtest.h>

#include <thread>

namespace kiosk {
namespace {

struct Event {
  std::uint64_t sequence;
  char text[24];
};

TEST(SpscQueue, EmptyQueuePopsNothing) {
  SpscQueue<int, 4> q;
  EXPECT_FALSE(q.pop().has_value());
  EXPECT_EQ(q.size(), 0u);
}

TEST(SpscQueue, PopsInPushOrder) {
  SpscQueue<int, 4> q;
  EXPECT_TRUE(q.push(1));
  EXPECT_TRUE(q.push(2));
  EXPECT_TRUE(q.push(3));
  EXPECT_EQ(q.size(), 3u);
  EXPECT_EQ(q.pop(), 1);
  EXPECT_EQ(q.pop(), 2);
  EXPECT_EQ(q.pop(), 3);
  EXPECT_FALSE(q.pop());
}

TEST(SpscQueue, FullQueueRefusesAndKeepsWhatItHas) {
  SpscQueue<int, 2> q;
  EXPECT_TRUE(q.push(1));
  EXPECT_TRUE(q.push(2));
  EXPECT_FALSE(q.push(3));
  EXPECT_EQ(q.pop(), 1);
  EXPECT_TRUE(q.push(4));
  EXPECT_EQ(q.pop(), 2);
  EXPECT_EQ(q.pop(), 4);
}

TEST(SpscQueue, WrapsAroundManyTimes) {
  SpscQueue<int, 3> q;
  for (int i = 0; i < 1000; ++i) {
    ASSERT_TRUE(q.push(i));
    ASSERT_EQ(q.pop(), i);
  }
  EXPECT_EQ(q.capacity(), 3u);
}

TEST(SpscQueue, TwoThreadsTransferEveryEventInOrder) {
  constexpr std::uint64_t kCount = 200'000;
  SpscQueue<Event, 16> q;
  std::thread producer([&] {
    for (std::uint64_t i = 0; i < kCount;) {
      Event e{i, {}};
      e.text[0] = char('a' + i % 26);
      if (q.push(e)) ++i;
      else std::this_thread::yield();
    }
  });
  std::uint64_t expected = 0;
  bool in_order = true;
  while (expected < kCount) {
    if (auto e = q.pop()) {
      in_order = in_order && e->sequence == expected && e->text[0] == char('a' + expected % 26);
      ++expected;
    } else {
      std::this_thread::yield();
    }
  }
  producer.join();
  EXPECT_TRUE(in_order);
  EXPECT_FALSE(q.pop());
}

}  // namespace
}  // namespace kiosk
