// V4l2DepthSource against the in-memory fake: negotiation and its refusals, frames converted
// with their kernel timestamps, short / error buffers skipped, spurious wake-ups, the poll
// deadline, sequence gaps counted, the camera unplugged mid-stream and reopened.
#include <gtest/gtest.h>

#include <numeric>

#include "fake_v4l2_io.hpp"
#include "hal/v4l2/v4l2_depth_source.hpp"

namespace kiosk::hal::v4l2 {
namespace {

using test::FakeV4l2Device;
using test::FakeV4l2Io;
constexpr std::int64_t kMs = 1'000'000;

V4l2DepthConfig d435(int w = 640, int h = 480) {
  V4l2DepthConfig c;
  c.device = "/dev/video2";
  c.intrinsics = {w, h, 385.0f, 385.0f, w / 2.0f, h / 2.0f};
  return c;
}

std::vector<std::uint16_t> ramp(int w, int h, std::uint16_t start) {
  std::vector<std::uint16_t> v(static_cast<std::size_t>(w * h));
  std::iota(v.begin(), v.end(), start);
  return v;
}

class V4l2Source : public ::testing::Test {
 protected:
  std::unique_ptr<V4l2DepthSource> open_ok(V4l2DepthConfig c = d435()) {
    auto s = V4l2DepthSource::open(std::move(c), io_);
    EXPECT_TRUE(s.ok()) << (s ? "" : s.error().message);
    if (!s) return nullptr;
    image_.allocate((*s)->intrinsics());
    return std::move(*s);
  }
  std::string open_error(V4l2DepthConfig c = d435()) {
    auto s = V4l2DepthSource::open(std::move(c), io_);
    return s ? "" : s.error().message;
  }
  FakeV4l2Device device_;
  FakeV4l2Io io_{device_};
  tracking::DepthImage image_;
};

TEST_F(V4l2Source, NegotiatesZ16AtTheBoardsSizeAndStreamsARingOfBuffers) {
  auto s = open_ok();
  ASSERT_TRUE(s);
  EXPECT_TRUE(io_.streaming());
  EXPECT_EQ(io_.mapped(), 4u);
  EXPECT_EQ(io_.queued(), 4u);
  EXPECT_EQ(s->stream().driver, "uvcvideo");
  EXPECT_EQ(s->stream().pixel_format, std::uint32_t(V4L2_PIX_FMT_Z16));
  EXPECT_EQ(s->stream().bytes_per_line, 1280u);
  EXPECT_EQ(s->stream().buffer_count, 4);
  EXPECT_DOUBLE_EQ(s->stream().fps, 30.0);
  s.reset();
  EXPECT_EQ(io_.mapped(), 0u);
  EXPECT_EQ(io_.open_fds(), 0);
}

TEST_F(V4l2Source, ABareByIdNameOpensUnderDevV4lById) {
  V4l2DepthConfig c = d435();
  c.device = "usb-Intel_R__RealSense_TM__Depth_Camera_435-video-index0";
  EXPECT_NE(open_error(c).find("/dev/v4l/by-id/usb-Intel_R__RealSense_TM__Depth_Camera_435-video-index0"),
            std::string::npos);
  EXPECT_EQ(io_.last_open_path, "/dev/v4l/by-id/usb-Intel_R__RealSense_TM__Depth_Camera_435-video-index0");
}

TEST_F(V4l2Source, ConvertsFramesWithTheirTimestampSequenceAndDepthUnits) {
  V4l2DepthConfig c = d435();
  c.depth_units_mm = 0.5f;
  auto s = open_ok(c);
  ASSERT_TRUE(s);
  const auto counts = ramp(640, 480, 100);
  ASSERT_TRUE(io_.deliver(counts, 7'000 * kMs));
  auto got = s->read_frame(7'001 * kMs, 7'034 * kMs, image_);
  ASSERT_TRUE(got.ok()) << got.error().message;
  ASSERT_TRUE(*got);
  EXPECT_EQ(image_.timestamp_ns, 7'000 * kMs);
  EXPECT_EQ(image_.sequence, 0u);
  EXPECT_EQ(image_.depth_mm[0], 50);
  EXPECT_EQ(image_.depth_mm[1], 51);  // 101 * 0.5 = 50.5, rounded up
  EXPECT_EQ(image_.depth_mm[640 * 479 + 639], std::uint16_t((100 + 640 * 480 - 1) % 65536 / 2.0 + 0.5));
  EXPECT_EQ(io_.queued(), 4u) << "the buffer goes back to the driver";
  EXPECT_EQ(s->stats().frames, 1u);
}

TEST_F(V4l2Source, PaddedRowsAreRead) {
  device_.row_padding_bytes = 64;
  FakeV4l2Io io(device_);
  auto s = V4l2DepthSource::open(d435(), io);
  ASSERT_TRUE(s.ok()) << s.error().message;
  image_.allocate((*s)->intrinsics());
  const auto counts = ramp(640, 480, 0);
  io.deliver(counts, 0);
  ASSERT_TRUE(*(*s)->read_frame(0, 0, image_));
  EXPECT_EQ((*s)->stream().bytes_per_line, 1344u);
  EXPECT_EQ(image_.depth_mm[640 * 3 + 5], counts[640 * 3 + 5]);
}

TEST_F(V4l2Source, AFormatTheCameraDoesNotOfferIsRefusedListingWhatItOffers) {
  V4l2DepthConfig c = d435();
  c.pixel_format = V4L2_PIX_FMT_Y16;
  EXPECT_EQ(open_error(c),
            "depth.format: /dev/video2 (uvcvideo, Intel(R) RealSense(TM) Depth Ca) offers Z16 , YUYV, not Y16 ");
  EXPECT_EQ(io_.open_fds(), 0);
}

TEST_F(V4l2Source, ASizeTheDriverChangesIsRefused) {
  EXPECT_EQ(open_error(d435(640, 400)),
            "depth.width/height: /dev/video2 (uvcvideo, Intel(R) RealSense(TM) Depth Ca) gives 640x480 Z16 , not "
            "640x400 Z16 ");
}

TEST_F(V4l2Source, NodesThatCannotStreamAreRefused) {
  device_.device_caps = V4L2_CAP_META_CAPTURE | V4L2_CAP_STREAMING;
  FakeV4l2Io meta(device_);
  auto s = V4l2DepthSource::open(d435(), meta);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("not a streaming capture node"), std::string::npos) << s.error().message;
}

TEST_F(V4l2Source, EveryFailingSetupCallIsNamedAndLeavesNothingOpen) {
  const std::vector<std::pair<unsigned long, std::string>> calls = {{VIDIOC_QUERYCAP, "not a V4L2 device"},
                                                                    {VIDIOC_S_FMT, "S_FMT refused"},
                                                                    {VIDIOC_S_PARM, "S_PARM"},
                                                                    {VIDIOC_REQBUFS, "REQBUFS"},
                                                                    {VIDIOC_QUERYBUF, "QUERYBUF 0"},
                                                                    {VIDIOC_QBUF, "QBUF 0"},
                                                                    {VIDIOC_STREAMON, "STREAMON"}};
  for (const auto& [request, words] : calls) {
    io_.fail_next(request, EIO);
    const std::string e = open_error();
    EXPECT_NE(e.find(words), std::string::npos) << e;
    EXPECT_EQ(e.rfind("depth.", 0), 0u) << e;
    EXPECT_EQ(io_.open_fds(), 0) << words;
    EXPECT_EQ(io_.mapped(), 0u) << words;
  }
  io_.fail_next_mmap(ENOMEM);
  EXPECT_NE(open_error().find("mmap buffer 0"), std::string::npos);
  EXPECT_EQ(io_.open_fds(), 0);
}

TEST_F(V4l2Source, ADriverWithoutFrameRatesStillStreams) {
  device_.has_s_parm = false;
  FakeV4l2Io io(device_);
  auto s = V4l2DepthSource::open(d435(), io);
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_EQ((*s)->stream().fps, 0.0);
}

TEST_F(V4l2Source, TooFewBuffersAreRefused) {
  device_.max_buffers = 1;
  FakeV4l2Io io(device_);
  auto s = V4l2DepthSource::open(d435(), io);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("gave 1 buffers"), std::string::npos) << s.error().message;
}

TEST_F(V4l2Source, ConfigErrorsNameTheKey) {
  V4l2DepthConfig c = d435();
  c.fps = 0;
  EXPECT_EQ(open_error(c), "depth.fps: 0 is outside 1..300");
  c = d435();
  c.depth_units_mm = -1;
  EXPECT_EQ(open_error(c), "depth.depth_units_mm: must be > 0 and <= 1000");
  c = d435();
  c.device.clear();
  EXPECT_EQ(open_error(c), "depth.device: empty (a path or a /dev/v4l/by-id name)");
  c = d435();
  c.pixel_format = V4L2_PIX_FMT_YUYV;
  EXPECT_EQ(open_error(c), "depth.format: \"YUYV\" is not a 16-bit depth format (Z16, or Y16 for test devices)");
  c = d435();
  c.buffer_count = 1;
  EXPECT_EQ(open_error(c), "depth.buffers: 1 is outside 2..32");
}

TEST_F(V4l2Source, ShortAndErrorFlaggedBuffersAreSkippedAndCounted) {
  auto s = open_ok();
  ASSERT_TRUE(s);
  const auto counts = ramp(640, 480, 0);
  io_.deliver(counts, 1 * kMs, 1280 * 479);  // one row short
  io_.deliver(counts, 2 * kMs, 0, true);     // V4L2_BUF_FLAG_ERROR
  io_.deliver(counts, 3 * kMs);
  auto got = s->read_frame(0, 40 * kMs, image_);
  ASSERT_TRUE(got.ok());
  EXPECT_TRUE(*got) << "the good frame after the two bad ones";
  EXPECT_EQ(image_.sequence, 2u);
  EXPECT_EQ(s->stats().short_buffers, 1u);
  EXPECT_EQ(s->stats().error_buffers, 1u);
  EXPECT_EQ(io_.queued(), 4u);
}

TEST_F(V4l2Source, ASpuriousWakeUpIsNotAnError) {
  auto s = open_ok();
  ASSERT_TRUE(s);
  io_.spurious_wakeup();  // poll says readable, DQBUF says EAGAIN
  auto got = s->read_frame(0, 10 * kMs, image_);
  ASSERT_TRUE(got.ok()) << got.error().message;
  EXPECT_FALSE(*got);
  EXPECT_EQ(s->stats().timeouts, 1u);
  EXPECT_EQ(s->stats().losses, 0u);
}

TEST_F(V4l2Source, PollWaitsForTheDeadlineRoundedUpToAMillisecond) {
  auto s = open_ok();
  ASSERT_TRUE(s);
  ASSERT_TRUE(s->read_frame(1'000 * kMs, 1'000 * kMs + 33'333'333, image_).ok());
  EXPECT_EQ(io_.last_poll_timeout_ms, 34);
  ASSERT_TRUE(s->read_frame(2'000 * kMs, 1'990 * kMs, image_).ok());  // deadline passed: just look
  EXPECT_EQ(io_.last_poll_timeout_ms, 0);
}

TEST_F(V4l2Source, SequenceGapsAreCounted) {
  auto s = open_ok();
  ASSERT_TRUE(s);
  const auto counts = ramp(640, 480, 0);
  for (int f = 0; f < 6; ++f) {
    if (f == 2) io_.skip_sequence(3);  // the driver dropped three frames
    io_.deliver(counts, f * 33 * kMs);
    ASSERT_TRUE(*s->read_frame(f * 33 * kMs, f * 33 * kMs + 40 * kMs, image_));
  }
  EXPECT_EQ(image_.sequence, 8u);
  EXPECT_EQ(s->stats().sequence_gaps, 3u);
  EXPECT_EQ(s->stats().frames, 6u);
}

TEST_F(V4l2Source, AnUnpluggedCameraIsReportedOnceAndReopenedWhenBack) {
  V4l2DepthConfig c = d435();
  c.retry_interval_ns = 500 * kMs;
  auto s = open_ok(c);
  ASSERT_TRUE(s);
  const auto counts = ramp(640, 480, 0);
  io_.deliver(counts, 0);
  ASSERT_TRUE(*s->read_frame(0, 40 * kMs, image_));
  io_.unplug();
  auto lost = s->read_frame(100 * kMs, 140 * kMs, image_);
  ASSERT_FALSE(lost.ok());
  EXPECT_NE(lost.error().message.find("depth.device: /dev/video2 (uvcvideo"), std::string::npos)
      << lost.error().message;
  EXPECT_NE(lost.error().message.find("lost"), std::string::npos) << lost.error().message;
  EXPECT_EQ(s->stats().losses, 1u);
  EXPECT_FALSE(s->stats().streaming);
  EXPECT_EQ(io_.mapped(), 0u) << "buffers unmapped on loss";
  EXPECT_EQ(io_.open_fds(), 0);
  auto waiting = s->read_frame(200 * kMs, 240 * kMs, image_);
  ASSERT_TRUE(waiting.ok());
  EXPECT_FALSE(*waiting);
  auto still_gone = s->read_frame(700 * kMs, 740 * kMs, image_);  // retried: ENOENT
  ASSERT_TRUE(still_gone.ok());
  EXPECT_NE(s->stats().last_error.find("no such device"), std::string::npos) << s->stats().last_error;
  io_.replug();
  ASSERT_TRUE(s->read_frame(800 * kMs, 840 * kMs, image_).ok());
  EXPECT_FALSE(s->stats().streaming) << "not before the next retry";
  ASSERT_TRUE(s->read_frame(1'300 * kMs, 1'340 * kMs, image_).ok());
  EXPECT_TRUE(s->stats().streaming);
  EXPECT_EQ(s->stats().reconnects, 1u);
  io_.deliver(counts, 1'350 * kMs);
  auto back = s->read_frame(1'350 * kMs, 1'390 * kMs, image_);
  ASSERT_TRUE(back.ok());
  EXPECT_TRUE(*back);
}

TEST_F(V4l2Source, ENodevFromDequeueIsALoss) {
  auto s = open_ok();
  ASSERT_TRUE(s);
  io_.deliver(ramp(640, 480, 0), 0);
  io_.fail_next(VIDIOC_DQBUF, ENODEV);
  auto got = s->read_frame(0, 40 * kMs, image_);
  ASSERT_FALSE(got.ok());
  EXPECT_NE(got.error().message.find("DQBUF: No such device"), std::string::npos) << got.error().message;
}

TEST_F(V4l2Source, AnImageOfTheWrongSizeIsAnError) {
  auto s = open_ok();
  ASSERT_TRUE(s);
  tracking::DepthImage wrong;
  wrong.allocate({320, 240});
  EXPECT_FALSE(s->read_frame(0, 0, wrong).ok());
}

}  // namespace
}  // namespace kiosk::hal::v4l2
