// Timing: with the bus strict (microframes with no URB queued are lost), a 100 ms stall of
// libusb's event thread loses nothing with the default pool (24 transfers x 64 packets, 192 ms
// in flight) and loses at least the stall less what is queued with a 16 ms pool.
//
// No absolute timing is asserted. A loaded machine (2 cores shared by several builds) also
// loses microframes without any stall: the emulator's thread or libusb's is scheduled late,
// which no pool depth can prevent. So each case compares windows of the same run: the deep
// pool gets several stall windows and must ride out at least one of them with nothing lost (a
// stall of 100 ms with nothing lost is only possible with >= 100 ms queued, whatever the load),
// and the windows without a stall beside them say how much the load alone cost; the shallow
// pool must lose in every stall at least what physics says (load can only add to it).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "emulator_fixture.hpp"

namespace kiosk::hal::kinect2 {
namespace {

constexpr int kStallMs = 100;
constexpr std::uint64_t kMicroframesPerMs = 8;
constexpr int kFramesPerWindow = 10;

emulator::DeviceOptions strict() {
  emulator::DeviceOptions o;
  o.strict_bus_timing = true;
  return o;
}

struct WindowLoss {
  std::uint64_t microframes = 0;  // lost on the bus: no URB queued when they passed
  std::uint64_t frames_incomplete = 0;
  std::uint64_t frames_never_complete = 0;  // started by the sensor, never assembled whole
  int frames_read = 0;
};

// One window: optionally a stall of the event thread, then kFramesPerWindow frames read.
WindowLoss window(emulator::EmulatedKinect& kinect, Kinect2DepthSource& source, tracking::DepthImage& image,
                  bool stall) {
  const std::uint64_t lost_before = kinect.counters().microframes_without_urb;
  const std::uint64_t incomplete_before = source.stats().assembler.frames_incomplete;
  const std::uint64_t started_before = kinect.counters().frames_started;
  const std::uint64_t complete_before = source.stats().assembler.frames_complete;
  if (stall) source.stall_event_thread_once(std::chrono::milliseconds(kStallMs));
  WindowLoss w;
  w.frames_read = test::read_frames(source, kFramesPerWindow, std::chrono::seconds(3), image);
  w.microframes = kinect.counters().microframes_without_urb - lost_before;
  w.frames_incomplete = source.stats().assembler.frames_incomplete - incomplete_before;
  const std::uint64_t started = kinect.counters().frames_started - started_before;
  const std::uint64_t complete = source.stats().assembler.frames_complete - complete_before;
  w.frames_never_complete = started > complete ? started - complete : 0;
  return w;
}

TEST(Kinect2Stream, HundredMillisecondStallOfTheEventThreadLosesNothing) {
  ASSERT_EQ(IsoPoolSettings{}.transfers, 24);
  ASSERT_GE(IsoPoolSettings{}.transfers * IsoPoolSettings{}.packets_per_transfer,
            static_cast<int>(kStallMs * kMicroframesPerMs))
      << "the default pool must hold more than the stall";
  auto kinect = test::make_kinect(strict());
  auto source = Kinect2DepthSource::open({});
  ASSERT_TRUE(source) << source.error().message;
  tracking::DepthImage image;
  image.allocate((*source)->intrinsics());
  ASSERT_EQ(test::read_frames(**source, 5, std::chrono::seconds(3), image), 5);
  // Up to 8 pairs (a window without, then one with a stall); the first clean stall ends it.
  constexpr int kMaxTries = 8;
  int clean_stalls = 0, tries = 0;
  std::uint64_t calm_lost = 0, stall_lost = 0;
  while (tries < kMaxTries && clean_stalls == 0) {
    ++tries;
    const WindowLoss calm = window(*kinect, **source, image, false);
    const WindowLoss stalled = window(*kinect, **source, image, true);
    ASSERT_EQ(calm.frames_read, kFramesPerWindow);
    ASSERT_EQ(stalled.frames_read, kFramesPerWindow) << "the stream goes on after the stall";
    calm_lost += calm.microframes;
    stall_lost += stalled.microframes;
    if (stalled.microframes == 0) {
      ++clean_stalls;
      EXPECT_EQ(stalled.frames_incomplete, 0u) << "nothing lost on the bus, no frame dropped";
    }
  }
  std::printf("deep pool: %d stall window(s); microframes lost: %llu in stalled windows, %llu in calm ones\n", tries,
              static_cast<unsigned long long>(stall_lost), static_cast<unsigned long long>(calm_lost));
  EXPECT_GE(clean_stalls, 1) << "no 100 ms stall of " << tries << " was ridden out (lost " << stall_lost
                             << " microframes in stalled windows, " << calm_lost << " in calm ones: the load)";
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
  // While the event thread sleeps nothing is resubmitted: at most the 16 ms queued before it
  // are covered, so at least the rest of the stall is lost (one microframe of rounding).
  const std::uint64_t queued_mf = static_cast<std::uint64_t>(s.pool.transfers * s.pool.packets_per_transfer);
  const std::uint64_t at_least = kStallMs * kMicroframesPerMs - queued_mf - 1;
  for (int i = 0; i < 2; ++i) {
    const WindowLoss stalled = window(*kinect, **source, image, true);
    EXPECT_GE(stalled.microframes, at_least) << "stall " << i;
    std::printf("shallow pool, stall %d: %llu microframes lost, %llu frames never complete (%llu dropped cut)\n", i,
                static_cast<unsigned long long>(stalled.microframes),
                static_cast<unsigned long long>(stalled.frames_never_complete),
                static_cast<unsigned long long>(stalled.frames_incomplete));
    // More than two frame periods lost on the bus: some frame the sensor sent never arrives
    // whole (cut, and dropped as incomplete, or lost entirely: a loss may end on a frame's edge).
    EXPECT_GT(stalled.frames_never_complete, 0u) << "stall " << i;
  }
}

}  // namespace
}  // namespace kiosk::hal::kinect2
