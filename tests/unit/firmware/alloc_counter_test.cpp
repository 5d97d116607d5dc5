// The project's one counting operator new (firmware/loop/alloc_counter): what it counts in each
// mode, and that every form of new is paired with its own delete (asan checks the pairing).
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <new>
#include <thread>
#include <vector>

#include "firmware/loop/alloc_counter.hpp"

namespace kiosk::firmware::alloc_counter {
namespace {

std::uint64_t allocations_of(auto&& work) {
  const auto before = count();
  work();
  return count() - before;
}

void allocate_on_another_thread(bool excluded) {
  std::thread([excluded] {
    if (excluded) exclude_this_thread();
    auto p = std::make_unique<int>(7);
    EXPECT_EQ(*p, 7);
  }).join();
}

TEST(AllocCounter, IsTheProgramsOperatorNew) { EXPECT_TRUE(installed()); }

TEST(AllocCounter, CountsOnlyInsideACountedScope) {
  EXPECT_EQ(allocations_of([] { auto p = std::make_unique<int>(1); }), 0u);
  EXPECT_EQ(allocations_of([] {
              CountedScope counted;
              auto p = std::make_unique<int>(1);
              auto q = std::make_unique<int[]>(4);
            }),
            2u);
}

TEST(AllocCounter, EveryFormOfNewIsCounted) {
  const auto n = allocations_of([] {
    CountedScope counted;
    struct alignas(64) Wide {
      char bytes[64];
    };
    auto aligned = std::make_unique<Wide>();
    auto aligned_array = std::make_unique<Wide[]>(3);
    std::unique_ptr<int> nothrow(new (std::nothrow) int(3));
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(aligned.get()) % 64, 0u);
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(aligned_array.get()) % 64, 0u);
  });
  EXPECT_EQ(n, 3u);
}

TEST(AllocCounter, StableSortsTemporaryBufferIsCountedAndFreedByItsOwnForm) {
  std::vector<int> v(1000);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = static_cast<int>((i * 7919) % 1000);
  const auto n = allocations_of([&] {
    CountedScope counted;
    std::stable_sort(v.begin(), v.end());  // takes a nothrow buffer
  });
  EXPECT_GE(n, 1u);
  EXPECT_TRUE(std::is_sorted(v.begin(), v.end()));
}

TEST(AllocCounter, PerThreadModeLeavesOtherThreadsOut) {
  EXPECT_EQ(allocations_of([] {
              CountedScope counted;
              allocate_on_another_thread(false);
            }),
            1u);  // the std::thread's own state, made on this thread; not the worker's int
}

TEST(AllocCounter, ProcessWideModeCountsEveryThreadButExcludedOnes) {
  const auto everyone = allocations_of([] {
    count_all_threads(true);
    allocate_on_another_thread(false);
    count_all_threads(false);
  });
  const auto excluded = allocations_of([] {
    count_all_threads(true);
    allocate_on_another_thread(true);
    count_all_threads(false);
  });
  EXPECT_EQ(everyone, excluded + 1);  // the worker's int is counted only when not excluded
}

}  // namespace
}  // namespace kiosk::firmware::alloc_counter
