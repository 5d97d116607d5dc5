// Streaming allocates nothing per frame: a counting operator new around read_frame().
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "fake_v4l2_io.hpp"
#include "hal/v4l2/v4l2_depth_source.hpp"

namespace {
std::atomic<long> g_allocations{0};
}

void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace kiosk::hal::v4l2 {
namespace {

TEST(V4l2NoAllocation, ReadFrameAllocatesNothingPerFrame) {
  test::FakeV4l2Io io;
  V4l2DepthConfig c;
  c.device = "/dev/video2";
  c.intrinsics = {640, 480, 385.0f, 385.0f, 320.0f, 240.0f};
  c.depth_units_mm = 0.1f;
  auto s = V4l2DepthSource::open(c, io);
  ASSERT_TRUE(s.ok()) << s.error().message;
  tracking::DepthImage image;
  image.allocate((*s)->intrinsics());
  const std::vector<std::uint16_t> counts(640 * 480, 1234);
  const long before = g_allocations.load();
  int frames = 0;
  for (int f = 0; f < 100; ++f) {
    io.deliver(counts, f);
    auto got = (*s)->read_frame(f, f + 1, image);
    frames += got.ok() && *got;
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_EQ(frames, 100);
  EXPECT_EQ(image.depth_mm[0], 123);
}

}  // namespace
}  // namespace kiosk::hal::v4l2
