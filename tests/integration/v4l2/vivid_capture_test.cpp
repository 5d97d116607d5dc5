// hal/v4l2 against the kernel's vivid driver (the VM harness: `modprobe vivid n_devs=1`):
// Y16 (vivid offers no Z16; the memory layout is the same) at 640 x 480 by mmap streaming
// through SystemV4l2Io, frames in order with monotonic timestamps, the sequence gaps of a slow
// emulated CPU counted and reported, the tracker run on every frame. Skips without vivid.
#include <fcntl.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>

#include "fake_v4l2_io.hpp"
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

struct CaptureResult {
  int frames = 0;
  std::uint64_t last_sequence = 0;
};

// Reads `want` frames (60 s at most), checking order and stamps, the tracker on each.
CaptureResult capture(V4l2DepthSource& source, int want, tracking::Tracker& tracker) {
  tracking::DepthImage image;
  image.allocate(source.intrinsics());
  CaptureResult r;
  std::int64_t last_timestamp = 0;
  const std::int64_t give_up = monotonic_ns() + 60'000'000'000;  // TCG runs vivid at ~5 fps
  while (r.frames < want && monotonic_ns() < give_up) {
    const std::int64_t now = monotonic_ns();
    auto got = source.read_frame(now, now + 2'000'000'000, image);
    EXPECT_TRUE(got.ok()) << got.error().message;
    if (!got) break;
    if (!*got) continue;
    if (r.frames > 0) {
      EXPECT_GT(image.sequence, r.last_sequence) << "frames in order";
      EXPECT_GT(image.timestamp_ns, last_timestamp) << "monotonic buffer timestamps";
    }
    // On CLOCK_MONOTONIC, not realtime (which would be decades away). Not "before now": vivid
    // stamps a buffer with its frame's nominal time, seen ~32 ms ahead of now, and under TCG a
    // buffer waits up to ~0.5 s before it is dequeued; 5 s tells the clocks apart either way.
    const std::int64_t after = monotonic_ns();
    EXPECT_LT(std::abs(image.timestamp_ns - after), 5'000'000'000) << "CLOCK_MONOTONIC, not realtime";
    r.last_sequence = image.sequence;
    last_timestamp = image.timestamp_ns;
    (void)tracker.update(image.view());
    ++r.frames;
  }
  return r;
}

V4l2DepthConfig vivid_config(const std::string& device) {
  V4l2DepthConfig c;
  c.device = device;
  c.pixel_format = V4L2_PIX_FMT_Y16;
  c.fps = 30;
  c.intrinsics = {640, 480, 525.0f, 525.0f, 320.0f, 240.0f};
  c.pose = tracking::sensor_pose_from_mount({0.6f, 2.2f, 0.05f}, 35.0f, 0.0f);
  return c;
}

void check_stream(V4l2DepthSource& source, const std::string& device) {
  auto tracker = tracking::Tracker::create({}, source.intrinsics(), source.pose());
  ASSERT_TRUE(tracker.ok()) << tracker.error().message;
  constexpr int kFrames = 40;
  const CaptureResult r = capture(source, kFrames, *tracker);
  const V4l2Stats& s = source.stats();
  std::printf(
      "%s (%s, %s): %d frames, %llu sequence gaps, %llu short, %llu error buffers, %llu timeouts, %.1f fps set\n",
      device.c_str(), source.stream().driver.c_str(), source.stream().card.c_str(), r.frames,
      (unsigned long long)s.sequence_gaps, (unsigned long long)s.short_buffers, (unsigned long long)s.error_buffers,
      (unsigned long long)s.timeouts, source.stream().fps);
  ::testing::Test::RecordProperty("sequence_gaps", std::to_string(s.sequence_gaps));
  EXPECT_EQ(r.frames, kFrames);
  EXPECT_EQ(s.frames, std::uint64_t(r.frames));
  EXPECT_EQ(r.last_sequence + 1, std::uint64_t(r.frames) + s.sequence_gaps + s.short_buffers + s.error_buffers)
      << "every sequence number is a frame, a gap or a skipped buffer";
  EXPECT_EQ(tracker->rejected_frames(), 0u);
}

TEST(VividCapture, StreamsY16InOrderCountsGapsAndFeedsTheTracker) {
  const std::string device = find_vivid();
  if (device.empty()) GTEST_SKIP() << "no vivid capture node (runs in the VM harness: ./dev vm-test)";
  auto source = V4l2DepthSource::open(vivid_config(device));
  ASSERT_TRUE(source.ok()) << source.error().message;
  check_stream(**source, device);
}

// The same checks against the in-memory node of tests/unit/v4l2 streaming a vivid-like Y16
// with dropped frames, so that the VM run starts from checks that are known to hold.
TEST(VividCapture, TheChecksHoldOnTheFakeNodeWithDroppedFrames) {
  test::FakeV4l2Device vivid_like;
  vivid_like.driver = "vivid";
  vivid_like.card = "vivid-000-vid-cap";
  vivid_like.formats = {V4L2_PIX_FMT_YUYV, V4L2_PIX_FMT_Y16};
  vivid_like.path = "/dev/video0";
  test::FakeV4l2Io io(vivid_like);
  // A "driver" that fills a buffer whenever the source polls, and drops every fifth frame.
  std::vector<std::uint16_t> frame(640 * 480, 2000);
  struct Driver final : hal::v4l2::V4l2Io {
    test::FakeV4l2Io* io;
    std::vector<std::uint16_t>* frame;
    int n = 0;
    int open(const char* p, int f) override { return io->open(p, f); }
    int close(int fd) override { return io->close(fd); }
    int ioctl(int fd, unsigned long r, void* a) override { return io->ioctl(fd, r, a); }
    void* mmap(std::size_t l, int fd, off_t o) override { return io->mmap(l, fd, o); }
    int munmap(void* a, std::size_t l) override { return io->munmap(a, l); }
    int poll(pollfd* fds, nfds_t c, int t) override {
      if (++n % 5 == 0) io->skip_sequence(1);
      io->deliver(*frame, monotonic_ns());
      return io->poll(fds, c, t);
    }
  };
  Driver driver;
  driver.io = &io;
  driver.frame = &frame;
  auto driven = V4l2DepthSource::open(vivid_config("/dev/video0"), driver);
  ASSERT_TRUE(driven.ok()) << driven.error().message;
  check_stream(**driven, "/dev/video0");
  EXPECT_GT((*driven)->stats().sequence_gaps, 0u);
}

}  // namespace
}  // namespace kiosk::hal::v4l2
