// Tracker::update allocates nothing: counted by the project's counting operator new
// (firmware/loop/alloc_counter) on the test thread.
#include <gtest/gtest.h>

#include "firmware/loop/alloc_counter.hpp"
#include "sim_scene.hpp"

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
  const auto before = firmware::alloc_counter::count();
  int seen_frames = 0;
  for (int k = 0; k < 150; ++k) {
    ASSERT_TRUE((*source)->read_frame(k * 33'333'333LL, 0, image));
    firmware::alloc_counter::CountedScope counted;
    seen_frames += tracker->update(image.view()).seen ? 1 : 0;
  }
  EXPECT_EQ(firmware::alloc_counter::count() - before, 0u);
  EXPECT_GT(seen_frames, 50);
}

}  // namespace
}  // namespace kiosk::tracking
