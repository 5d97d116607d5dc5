// The emulated Kinect streaming through the real libusb at 30 fps: frames decode back to the
// scene (filters off: median error <= 5 mm, >= 98 % valid), timestamps follow the device clock,
// a 100 ms stall of the event thread loses nothing, a slow reader gets the newest frame.
#include <gtest/gtest.h>

#include <cstdio>

#include "emulator_fixture.hpp"

namespace kiosk::hal::kinect2 {
namespace {

TEST(Kinect2Stream, ThirtyFramesPerSecondDecodedToTheScene) {
  auto kinect = test::make_kinect();
  auto source = Kinect2DepthSource::open({});
  ASSERT_TRUE(source) << source.error().message;
  tracking::DepthImage image;
  image.allocate((*source)->intrinsics());
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<std::int64_t> stamps;
  for (int i = 0; i < 45 && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(6); ++i) {
    if (test::read_frames(**source, 1, std::chrono::seconds(1), image) == 1) stamps.push_back(image.timestamp_ns);
  }
  const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const Kinect2Stats diag = (*source)->stats();
  std::printf("frames %zu in %.2f s; incomplete %llu, dropped busy %llu, lost microframes %llu, decode cpu %.1f ms/frame\n",
              stamps.size(), std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
              static_cast<unsigned long long>(diag.assembler.frames_incomplete),
              static_cast<unsigned long long>(diag.frames_dropped_busy),
              static_cast<unsigned long long>(kinect->counters().microframes_without_urb),
              diag.decode_cpu_ns / 1e6 / std::max<double>(1, static_cast<double>(diag.frames_decoded)));
  ASSERT_GE(stamps.size(), 40u);
  EXPECT_LT(elapsed_s, 2.5) << "45 frames at 30 fps";
  for (std::size_t i = 1; i < stamps.size(); ++i) {
    const double dt_ms = (stamps[i] - stamps[i - 1]) / 1e6;
    EXPECT_GT(dt_ms, 30.0);
    EXPECT_LT(dt_ms, 70.0);
  }
  const auto truth = test::room_with_people(kinect->options().tables, 0.0);
  const test::Comparison c = test::compare(truth, image.depth_mm);
  EXPECT_LE(c.median_error_mm, 5.0);
  EXPECT_GE(c.valid_share, 0.98);
  const Kinect2Stats st = (*source)->stats();
  EXPECT_EQ(st.assembler.frames_incomplete, 0u);
  EXPECT_EQ(st.iso.packets_bad_status, 0u);
  EXPECT_EQ(image.intrinsics.fx_px, kinect->options().tables.params.fx);
}

TEST(Kinect2Stream, HundredMillisecondStallOfTheEventThreadLosesNothing) {
  auto kinect = test::make_kinect();
  auto source = Kinect2DepthSource::open({});
  ASSERT_TRUE(source) << source.error().message;
  tracking::DepthImage image;
  image.allocate((*source)->intrinsics());
  ASSERT_EQ(test::read_frames(**source, 5, std::chrono::seconds(3), image), 5);
  const auto lost_before = kinect->counters().microframes_without_urb;
  (*source)->stall_event_thread_once(std::chrono::milliseconds(100));
  ASSERT_EQ(test::read_frames(**source, 10, std::chrono::seconds(3), image), 10);
  EXPECT_EQ(kinect->counters().microframes_without_urb, lost_before);
  EXPECT_EQ((*source)->stats().assembler.frames_incomplete, 0u);
}

TEST(Kinect2Stream, ShallowPoolLosesFramesInTheSameStall) {
  auto kinect = test::make_kinect();
  Kinect2Settings s;
  s.pool.transfers = 16;  // 16 ms in flight
  auto source = Kinect2DepthSource::open(s);
  ASSERT_TRUE(source) << source.error().message;
  tracking::DepthImage image;
  image.allocate((*source)->intrinsics());
  ASSERT_EQ(test::read_frames(**source, 5, std::chrono::seconds(3), image), 5);
  (*source)->stall_event_thread_once(std::chrono::milliseconds(100));
  test::read_frames(**source, 10, std::chrono::seconds(3), image);
  EXPECT_GT(kinect->counters().microframes_without_urb, 0u);
}

TEST(Kinect2Stream, SlowReaderGetsTheNewestFrameAndDropsAreCounted) {
  auto kinect = test::make_kinect();
  auto source = Kinect2DepthSource::open({});
  ASSERT_TRUE(source) << source.error().message;
  tracking::DepthImage image;
  image.allocate((*source)->intrinsics());
  ASSERT_EQ(test::read_frames(**source, 2, std::chrono::seconds(3), image), 2);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ASSERT_EQ(test::read_frames(**source, 1, std::chrono::seconds(1), image), 1);
  EXPECT_GE((*source)->stats().frames_dropped_busy, 5u);
}

}  // namespace
}  // namespace kiosk::hal::kinect2
