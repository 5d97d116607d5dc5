// The emulated Kinect streaming through the real libusb at 30 fps: frames decode back to the
// scene (filters off: median error <= 5 mm, >= 98 % valid), timestamps follow the device clock,
// a slow reader gets the newest frame. (The stall tests, timing-sensitive: kinect2_timing_test.)
#include <gtest/gtest.h>

#include <cmath>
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
  for (int i = 0; i < 45 && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(12); ++i) {
    if (test::read_frames(**source, 1, std::chrono::seconds(1), image) == 1) stamps.push_back(image.timestamp_ns);
  }
  const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const Kinect2Stats diag = (*source)->stats();
  std::printf(
      "frames %zu in %.2f s; incomplete %llu, dropped busy %llu, lost microframes %llu, decode cpu %.1f ms/frame\n",
      stamps.size(), std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
      static_cast<unsigned long long>(diag.assembler.frames_incomplete),
      static_cast<unsigned long long>(diag.frames_dropped_busy),
      static_cast<unsigned long long>(kinect->counters().microframes_without_urb),
      diag.decode_cpu_ns / 1e6 / std::max<double>(1, static_cast<double>(diag.frames_decoded)));
  ASSERT_GE(stamps.size(), 40u);
  EXPECT_GT(elapsed_s, 1.3) << "the sensor's pace: not faster than 30 fps";
  // The device clock says 30 fps: frames 33.3 ms apart (a slow reader skips some: multiples;
  // a lagging emulator makes the stamps re-anchor to the reader's clock now and then).
  std::size_t on_the_device_clock = 0;
  for (std::size_t i = 1; i < stamps.size(); ++i) {
    const double frames = (stamps[i] - stamps[i - 1]) / 33.333e6;
    on_the_device_clock += std::fabs(frames - std::round(frames)) < 0.05 && frames > 0.5;
  }
  EXPECT_GE(on_the_device_clock, (stamps.size() - 1) * 8 / 10);
  const auto truth = test::room_with_people(kinect->options().tables, 0.0);
  const test::Comparison c = test::compare(truth, image.depth_mm);
  EXPECT_LE(c.median_error_mm, 5.0);
  EXPECT_GE(c.valid_share, 0.98);
  const Kinect2Stats st = (*source)->stats();
  EXPECT_EQ(st.assembler.frames_incomplete, 0u);
  EXPECT_EQ(st.iso.packets_bad_status, 0u);
  EXPECT_EQ(image.intrinsics.fx_px, kinect->options().tables.params.fx);
}

TEST(Kinect2Stream, SlowReaderGetsTheNewestFrameAndDropsAreCounted) {
  auto kinect = test::make_kinect();
  auto source = Kinect2DepthSource::open({});
  ASSERT_TRUE(source) << source.error().message;
  tracking::DepthImage image;
  image.allocate((*source)->intrinsics());
  ASSERT_EQ(test::read_frames(**source, 2, std::chrono::seconds(3), image), 2);
  // 600 ms: 18 frames at 30 fps, still >= 5 when a loaded machine's emulator manages ~13 fps.
  std::this_thread::sleep_for(std::chrono::milliseconds(600));
  ASSERT_EQ(test::read_frames(**source, 1, std::chrono::seconds(1), image), 1);
  EXPECT_GE((*source)->stats().frames_dropped_busy, 5u);
}

}  // namespace
}  // namespace kiosk::hal::kinect2
