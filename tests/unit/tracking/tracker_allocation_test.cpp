// Tracker::update allocates nothing: counted through a replaced global operator new.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "sim_scene.hpp"

// The replaced operator new/delete pair malloc and free on purpose; GCC cannot see that.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace kiosk::tracking {
namespace {

TEST(TrackerAllocation, UpdateAllocatesNothingOverAWalk) {
  const auto scenario = test::scene({test::walker({{0.8, {1.8f, 2.4f}}, {3.0, {0.8f, 1.2f}}, {4.0, {0.8f, 1.2f}}}),
                                     test::walker({{1.5, {0.0f, 2.0f}}, {3.5, {1.5f, 1.8f}}})});
  auto source = hal::sim::SimDepthSource::create(scenario, DepthIntrinsics{}, test::board_sensor_pose());
  ASSERT_TRUE(source);
  auto tracker = Tracker::create({}, DepthIntrinsics{}, test::board_sensor_pose());
  ASSERT_TRUE(tracker);
  DepthImage image;
  image.allocate(DepthIntrinsics{});
  long allocations = 0;
  int seen_frames = 0;
  for (int k = 0; k < 150; ++k) {
    ASSERT_TRUE((*source)->read_frame(k * 33'333'333LL, 0, image));
    g_counting = true;
    seen_frames += tracker->update(image.view()).seen ? 1 : 0;
    g_counting = false;
    allocations += g_allocations.exchange(0);
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_GT(seen_frames, 50);
}

}  // namespace
}  // namespace kiosk::tracking
