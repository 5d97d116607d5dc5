// No allocation per frame after the stream starts: operator new is counted process-wide while
// the driver streams and the reader decodes 30 frames (libusb's event thread with the packet
// callbacks and frame hand-over, the reader's wait + decode; the emulator's threads are not counted).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "emulator_fixture.hpp"

// counting_new.cpp: the global operator new of this binary.
extern std::atomic<bool> g_counting;
extern std::atomic<std::uint64_t> g_allocations;

namespace kiosk::hal::kinect2 {
namespace {

TEST(Kinect2Allocation, NoneWhileStreaming) {
  auto kinect = test::make_kinect();
  auto source = Kinect2DepthSource::open({});
  ASSERT_TRUE(source) << source.error().message;
  tracking::DepthImage image;
  image.allocate((*source)->intrinsics());
  ASSERT_EQ(test::read_frames(**source, 5, std::chrono::seconds(5), image), 5);
  g_allocations = 0;
  g_counting = true;
  int got = 0;
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (got < 30 && std::chrono::steady_clock::now() < until) {
    const std::int64_t now = test::mono_ns();
    auto r = (*source)->read_frame(now, now + 200'000'000, image);
    if (r && *r) ++got;
  }
  g_counting = false;
  EXPECT_EQ(got, 30);
  EXPECT_EQ(g_allocations.load(), 0u);
}

}  // namespace
}  // namespace kiosk::hal::kinect2
