// Each stream fault of issue 17 against the emulated Kinect, with its expected outcome: lost
// and reordered sub-images, bad footers, short and empty packets, per-packet iso errors, a
// stalled endpoint, unplug while streaming (reported gone, retried every second, resumed after
// replug). Never a crash, a hang or an unbounded queue: every read returns by its deadline.
#include <gtest/gtest.h>

#include <cerrno>

#include "emulator_fixture.hpp"
#include "hal/kinect2/bytes.hpp"

namespace kiosk::hal::kinect2 {
namespace {

struct FaultRun {
  int frames = 0;
  Kinect2Stats stats;
  test::Comparison last;
};

// Streams ~1 s with `faults` and reads what comes.
FaultRun run_with(const emulator::Faults& faults, int wanted = 20) {
  auto kinect = test::make_kinect();
  kinect->set_faults(faults);
  auto source = Kinect2DepthSource::open({});
  EXPECT_TRUE(source) << source.error().message;
  FaultRun run;
  if (!source) return run;
  tracking::DepthImage image;
  image.allocate((*source)->intrinsics());
  run.frames = test::read_frames(**source, wanted, std::chrono::milliseconds(wanted * 150 + 3000), image);
  run.stats = (*source)->stats();
  if (run.frames > 0) run.last = test::compare(test::room_with_people(kinect->options().tables), image.depth_mm);
  return run;
}

bool in_odd_frame(std::uint64_t mf) { return (mf * 3 / 800) % 2 == 1; }

TEST(Kinect2Faults, LostSubImagesDropTheirFramesOnly) {
  emulator::Faults f;
  f.sub_image_plan = [](std::uint32_t seq) {
    return seq % 2 ? std::vector<int>{0, 1, 2, 3, 5, 6, 7, 8, 9} : std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
  };
  const FaultRun r = run_with(f, 10);
  EXPECT_EQ(r.frames, 10);
  // Every other frame lost a sub-image: as many dropped as complete.
  EXPECT_NEAR(static_cast<double>(r.stats.assembler.frames_incomplete),
              static_cast<double>(r.stats.assembler.frames_complete), 2.0);
  EXPECT_LE(r.last.median_error_mm, 5.0);
}

TEST(Kinect2Faults, ReorderedSubImagesStillMakeFrames) {
  emulator::Faults f;
  f.sub_image_plan = [](std::uint32_t) { return std::vector<int>{5, 6, 7, 8, 9, 0, 1, 2, 3, 4}; };
  const FaultRun r = run_with(f);
  EXPECT_EQ(r.frames, 20);
  EXPECT_EQ(r.stats.assembler.frames_incomplete, 0u);
  EXPECT_LE(r.last.median_error_mm, 5.0);
  EXPECT_GE(r.last.valid_share, 0.98);
}

TEST(Kinect2Faults, BadFootersAreCountedAndTheirFramesDropped) {
  emulator::Faults f;
  f.packet = [](std::uint64_t mf, std::size_t& length, int&, std::uint8_t* data) {
    const std::uint64_t in_frame = mf - (mf * 3 / 800) * 800 / 3;
    if (length == kSubImageWithFooterBytes - 8 * kIsoPacketBytes && in_odd_frame(mf)) {
      std::span<std::uint8_t> footer(data + length - kFooterBytes, kFooterBytes);
      if (in_frame == 8) store_u32(footer, kFooterMagic0, 0xDEAD);    // sub-image 0
      if (in_frame == 17) store_u32(footer, kFooterLength, 1234);     // sub-image 1
      if (in_frame == 26) store_u32(footer, kFooterSubsequence, 12);  // sub-image 2
    }
  };
  const FaultRun r = run_with(f, 10);
  EXPECT_EQ(r.frames, 10);
  EXPECT_GT(r.stats.assembler.footers_bad_magic, 0u);
  EXPECT_GT(r.stats.assembler.footers_bad_length, 0u);
  EXPECT_GT(r.stats.assembler.footers_bad_subsequence, 0u);
  EXPECT_NEAR(static_cast<double>(r.stats.assembler.frames_incomplete),
              static_cast<double>(r.stats.assembler.frames_complete), 2.0);
}

TEST(Kinect2Faults, ShortAndEmptyPacketsLoseOnlyTheirSubImage) {
  emulator::Faults f;
  f.packet = [](std::uint64_t mf, std::size_t& length, int&, std::uint8_t*) {
    if (!in_odd_frame(mf) || length != kIsoPacketBytes) return;
    const std::uint64_t in_frame = mf - (mf * 3 / 800) * 800 / 3;
    if (in_frame == 40) length = 4096;  // short packet inside sub-image 4
    if (in_frame == 60) length = 0;     // empty packet inside sub-image 6
  };
  const FaultRun r = run_with(f, 10);
  EXPECT_EQ(r.frames, 10);
  EXPECT_GE(r.stats.assembler.sub_images_bad_size, r.stats.assembler.frames_incomplete);
  EXPECT_NEAR(static_cast<double>(r.stats.assembler.frames_incomplete),
              static_cast<double>(r.stats.assembler.frames_complete), 2.0);
  EXPECT_LE(r.last.median_error_mm, 5.0);
}

TEST(Kinect2Faults, PerPacketIsoErrorsSpoilTheirSubImage) {
  emulator::Faults f;
  f.packet = [](std::uint64_t mf, std::size_t&, int& status, std::uint8_t*) {
    const std::uint64_t in_frame = mf - (mf * 3 / 800) * 800 / 3;
    if (in_odd_frame(mf) && in_frame == 30) status = -EPROTO;
    if (in_odd_frame(mf) && in_frame == 31) status = -EOVERFLOW;
  };
  const FaultRun r = run_with(f, 10);
  EXPECT_EQ(r.frames, 10);
  EXPECT_GE(r.stats.iso.packets_bad_status, 2 * r.stats.assembler.frames_incomplete);
  EXPECT_GE(r.stats.assembler.sub_images_spoilt, r.stats.assembler.frames_incomplete);
  EXPECT_NEAR(static_cast<double>(r.stats.assembler.frames_incomplete),
              static_cast<double>(r.stats.assembler.frames_complete), 2.0);
}

TEST(Kinect2Faults, StalledEndpointForAWhileThenTheStreamResumes) {
  emulator::Faults f;
  // 300..500 ms into the stream (200 ms), in transfers of the default pool's length.
  const std::uint64_t ms_per_urb = static_cast<std::uint64_t>(IsoPoolSettings{}.packets_per_transfer) / 8;
  f.iso_urb_status = [ms_per_urb](std::uint64_t urb) {
    return urb * ms_per_urb >= 300 && urb * ms_per_urb < 500 ? -EPIPE : 0;
  };
  const FaultRun r = run_with(f, 30);
  EXPECT_EQ(r.frames, 30);
  EXPECT_GE(r.stats.iso.transfers_failed, 150u / ms_per_urb);
  EXPECT_EQ(r.stats.disconnects, 0u);
  EXPECT_LE(r.last.median_error_mm, 5.0);
}

TEST(Kinect2Faults, UnplugWhileStreamingIsReportedThenReplugResumes) {
  auto kinect = test::make_kinect();
  auto source = Kinect2DepthSource::open({});
  ASSERT_TRUE(source) << source.error().message;
  tracking::DepthImage image;
  image.allocate((*source)->intrinsics());
  ASSERT_EQ(test::read_frames(**source, 5, std::chrono::seconds(3), image), 5);
  kinect->unplug();
  // Gone within the frame timeout; every read returns by its deadline meanwhile.
  std::string error;
  const auto t0 = std::chrono::steady_clock::now();
  while (error.empty() && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(5)) {
    const std::int64_t now = test::mono_ns();
    const auto call = std::chrono::steady_clock::now();
    auto r = (*source)->read_frame(now, now + 100'000'000, image);
    EXPECT_LT(std::chrono::steady_clock::now() - call, std::chrono::milliseconds(2500));
    if (!r) error = r.error().message;
  }
  EXPECT_NE(error.find("sensor gone"), std::string::npos) << error;
  EXPECT_NE(error.find("retrying every 1000 ms"), std::string::npos) << error;
  EXPECT_FALSE((*source)->connected());
  // Still gone a second later (it retried and found nothing).
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));
  const std::int64_t now = test::mono_ns();
  EXPECT_FALSE((*source)->read_frame(now, now, image));
  kinect->replug();
  std::string last;
  EXPECT_EQ(test::read_frames(**source, 5, std::chrono::seconds(6), image, &last), 5) << last;
  EXPECT_TRUE((*source)->connected());
  const Kinect2Stats st = (*source)->stats();
  EXPECT_EQ(st.disconnects, 1u);
  EXPECT_EQ(st.reconnects, 1u);
  const test::Comparison c = test::compare(test::room_with_people(kinect->options().tables), image.depth_mm);
  EXPECT_LE(c.median_error_mm, 5.0);
}

}  // namespace
}  // namespace kiosk::hal::kinect2
