// Streaming allocates nothing per frame: the project's counting operator new
// (firmware/loop/alloc_counter) around read_frame().
#include <gtest/gtest.h>

#include "fake_v4l2_io.hpp"
#include "firmware/loop/alloc_counter.hpp"
#include "hal/v4l2/v4l2_depth_source.hpp"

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
  namespace counter = firmware::alloc_counter;
  const auto before = counter::count();
  counter::count_all_threads(true);
  int frames = 0;
  for (int f = 0; f < 100; ++f) {
    io.deliver(counts, f);
    auto got = (*s)->read_frame(f, f + 1, image);
    frames += got.ok() && *got;
  }
  counter::count_all_threads(false);
  EXPECT_EQ(counter::count() - before, 0u);
  EXPECT_EQ(frames, 100);
  EXPECT_EQ(image.depth_mm[0], 123);
}

}  // namespace
}  // namespace kiosk::hal::v4l2
