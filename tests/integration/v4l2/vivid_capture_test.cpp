// hal/v4l2 against the kernel's vivid driver (the VM harness: `modprobe vivid n_devs=1`):
// Y16 (vivid offers no Z16; the memory layout is the same) at 640 x 480 by mmap streaming
// through SystemV4l2Io, frames in order with monotonic timestamps, the sequence gaps of a slow
// emulated CPU counted and reported, the tracker run on every frame. Skips without vivid.
#include <fcntl.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <ctime>

#include "hal/v4l2/v4l2_depth_source.hpp"
#include "tracking/sensor_pose.hpp"
#include "tracking/tracker.hpp"

namespace kiosk::hal::v4l2 {
namespace {

std::int64_t monotonic_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return std::int64_t(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

// The first capture node whose driver is vivid, or "".
std::string find_vivid() {
  for (int i = 0; i < 64; ++i) {
    const std::string path = "/dev/video" + std::to_string(i);
    const int fd = ::open(path.c_str(), O_RDWR | O_NONBLOCK);
    if (fd < 0) continue;
    v4l2_capability cap{};
    const bool vivid = ioctl(fd, VIDIOC_QUERYCAP, &cap) == 0 &&
                       std::strcmp(reinterpret_cast<const char*>(cap.driver), "vivid") == 0 &&
                       (cap.device_caps & V4L2_CAP_VIDEO_CAPTURE);
    ::close(fd);
    if (vivid) return path;
  }
  return "";
}

TEST(VividCapture, StreamsY16InOrderCountsGapsAndFeedsTheTracker) {
  const std::string device = find_vivid();
  if (device.empty()) GTEST_SKIP() << "no vivid capture node (runs in the VM harness: ./dev vm-test)";
  V4l2DepthConfig c;
  c.device = device;
  c.pixel_format = V4L2_PIX_FMT_Y16;
  c.fps = 30;
  c.intrinsics = {640, 480, 525.0f, 525.0f, 320.0f, 240.0f};
  c.pose = tracking::sensor_pose_from_mount({0.6f, 2.2f, 0.05f}, 35.0f, 0.0f);
  auto source = V4l2DepthSource::open(c);
  ASSERT_TRUE(source.ok()) << source.error().message;
  auto tracker = tracking::Tracker::create({}, (*source)->intrinsics(), (*source)->pose());
  ASSERT_TRUE(tracker.ok()) << tracker.error().message;
  tracking::DepthImage image;
  image.allocate((*source)->intrinsics());

  constexpr int kFrames = 40;
  int frames = 0;
  std::uint64_t last_sequence = 0;
  std::int64_t last_timestamp = 0;
  const std::int64_t give_up = monotonic_ns() + 60'000'000'000;  // TCG runs vivid at ~5 fps
  while (frames < kFrames && monotonic_ns() < give_up) {
    const std::int64_t now = monotonic_ns();
    auto got = (*source)->read_frame(now, now + 2'000'000'000, image);
    ASSERT_TRUE(got.ok()) << got.error().message;
    if (!*got) continue;
    if (frames > 0) {
      EXPECT_GT(image.sequence, last_sequence) << "frames in order";
      EXPECT_GT(image.timestamp_ns, last_timestamp) << "monotonic buffer timestamps";
    }
    EXPECT_LE(image.timestamp_ns, monotonic_ns()) << "CLOCK_MONOTONIC, not realtime";
    last_sequence = image.sequence;
    last_timestamp = image.timestamp_ns;
    (void)tracker->update(image.view());
    ++frames;
  }
  const V4l2Stats& s = (*source)->stats();
  std::printf("vivid %s (%s): %d frames, %llu sequence gaps, %llu short, %llu error buffers, %llu timeouts, %.1f fps set\n",
              device.c_str(), (*source)->stream().card.c_str(), frames, (unsigned long long)s.sequence_gaps,
              (unsigned long long)s.short_buffers, (unsigned long long)s.error_buffers, (unsigned long long)s.timeouts,
              (*source)->stream().fps);
  ::testing::Test::RecordProperty("sequence_gaps", std::to_string(s.sequence_gaps));
  EXPECT_EQ(frames, kFrames);
  EXPECT_EQ(s.frames, std::uint64_t(frames));
  EXPECT_EQ(last_sequence + 1, std::uint64_t(frames) + s.sequence_gaps + s.short_buffers + s.error_buffers)
      << "every sequence number is a frame, a gap or a skipped buffer";
  EXPECT_EQ(tracker->rejected_frames(), 0u);
}

}  // namespace
}  // namespace kiosk::hal::v4l2
