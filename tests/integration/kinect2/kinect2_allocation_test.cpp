// No allocation per frame after the stream starts: operator new (the project's counting one,
// firmware/loop/alloc_counter) is counted process-wide while
// the driver streams and the reader decodes 30 frames (libusb's event thread with the packet
// callbacks and frame hand-over, the reader's wait + decode; the emulator's threads are not counted).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "emulator_fixture.hpp"
#include "firmware/loop/alloc_counter.hpp"

// The emulated device's threads are the test's, not the driver's: the counter leaves them out.
extern "C" void kinect2_emulator_thread_started() { kiosk::firmware::alloc_counter::exclude_this_thread(); }

namespace kiosk::hal::kinect2 {
namespace {

TEST(Kinect2Allocation, NoneWhileStreaming) {
  auto kinect = test::make_kinect();
  auto source = Kinect2DepthSource::open({});
  ASSERT_TRUE(source) << source.error().message;
  tracking::DepthImage image;
  image.allocate((*source)->intrinsics());
  ASSERT_EQ(test::read_frames(**source, 5, std::chrono::seconds(5), image), 5);
  namespace counter = firmware::alloc_counter;
  ASSERT_TRUE(counter::installed());
  const auto before = counter::count();
  counter::count_all_threads(true);
  int got = 0;
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (got < 30 && std::chrono::steady_clock::now() < until) {
    const std::int64_t now = test::mono_ns();
    auto r = (*source)->read_frame(now, now + 200'000'000, image);
    if (r && *r) ++got;
  }
  counter::count_all_threads(false);
  EXPECT_EQ(got, 30);
  EXPECT_EQ(counter::count() - before, 0u);
}

}  // namespace
}  // namespace kiosk::hal::kinect2
