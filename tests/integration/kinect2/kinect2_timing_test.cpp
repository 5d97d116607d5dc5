// Timing: with the bus strict (microframes with no URB queued are lost), a 100 ms stall of
// libusb's event thread loses nothing with the default pool (128 ms in flight) and loses data
// with a 16 ms pool. Real time on a shared machine is not guaranteed, so this is `slow`-labelled
// and meant for a quiet machine (it fails, not hangs, when the machine cannot keep up).
#include <gtest/gtest.h>

#include "emulator_fixture.hpp"

namespace kiosk::hal::kinect2 {
namespace {

emulator::DeviceOptions strict() {
  emulator::DeviceOptions o;
  o.strict_bus_timing = true;
  return o;
}

TEST(Kinect2Stream, HundredMillisecondStallOfTheEventThreadLosesNothing) {
  auto kinect = test::make_kinect(strict());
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
  auto kinect = test::make_kinect(strict());
  Kinect2Settings s;
  s.pool.transfers = 16;  // 16 ms in flight
  s.pool.packets_per_transfer = 8;
  auto source = Kinect2DepthSource::open(s);
  ASSERT_TRUE(source) << source.error().message;
  tracking::DepthImage image;
  image.allocate((*source)->intrinsics());
  ASSERT_EQ(test::read_frames(**source, 5, std::chrono::seconds(3), image), 5);
  (*source)->stall_event_thread_once(std::chrono::milliseconds(100));
  test::read_frames(**source, 10, std::chrono::seconds(3), image);
  EXPECT_GT(kinect->counters().microframes_without_urb, 0u);
}

}  // namespace
}  // namespace kiosk::hal::kinect2
