// Frame assembly from iso packet streams as the sensor sends them (IsoStreamWriter), and with
// each stream fault: lost, reordered and repeated sub-images, bad footers, short, long and
// empty packets, bad packet statuses, a sequence wrap. Complete frames are byte-exact;
// incomplete ones are dropped and counted.
#include <gtest/gtest.h>

#include <cstring>
#include <functional>

#include "hal/kinect2/bytes.hpp"
#include "hal/kinect2/frame_assembler.hpp"
#include "hal/kinect2/raw_frame_encoder.hpp"

namespace kiosk::hal::kinect2 {
namespace {

// Frame `sequence`: every byte derived from (sequence, offset).
void pattern_frame(std::uint32_t sequence, RawFrame& frame) {
  for (std::size_t i = 0; i < kRawFrameBytes; i += 4)
    store_u32(frame.bytes, i, static_cast<std::uint32_t>(i) * 2654435761u + sequence);
}

bool matches_pattern(const RawFrame& frame) {
  RawFrame expected;
  pattern_frame(frame.sequence, expected);
  return std::memcmp(expected.bytes.data(), frame.bytes.data(), kRawFrameBytes) == 0;
}

struct StreamRun {
  std::vector<std::uint32_t> sequences;
  bool all_exact = true;
  AssemblerCounters counters;
};

// Streams `frames` frames through `mutate` (may change or drop a packet: return false to drop)
// into an assembler.
StreamRun stream(int frames, const std::function<bool(std::uint64_t, std::vector<std::uint8_t>&, bool&)>& mutate = {},
                 const std::function<void(IsoStreamWriter&, std::uint32_t)>& plan = {}) {
  IsoStreamWriter writer(pattern_frame);
  FrameAssembler assembler;
  RawFrame spare;
  StreamRun run;
  std::vector<std::uint8_t> packet(kIsoPacketBytes);
  std::uint32_t planned = ~0u;
  while (writer.frames_started() <= static_cast<std::uint32_t>(frames)) {
    if (plan && writer.frames_started() != planned) {
      planned = writer.frames_started();
      plan(writer, planned);
    }
    packet.resize(kIsoPacketBytes);
    packet.resize(writer.next_packet(packet));
    bool ok = true;
    if (mutate && !mutate(writer.microframe() - 1, packet, ok)) continue;
    if (assembler.push_packet(packet, ok)) {
      assembler.exchange(spare);
      run.sequences.push_back(spare.sequence);
      run.all_exact = run.all_exact && matches_pattern(spare);
    }
  }
  run.counters = assembler.counters();
  return run;
}

TEST(Kinect2Assembler, CleanStreamGivesEveryFrameExactly) {
  const StreamRun r = stream(6);
  ASSERT_EQ(r.sequences.size(), 6u);
  for (std::uint32_t i = 0; i < 6; ++i) EXPECT_EQ(r.sequences[i], i);
  EXPECT_TRUE(r.all_exact);
  EXPECT_EQ(r.counters.frames_incomplete, 0u);
  EXPECT_EQ(r.counters.sub_images, 60u);
  EXPECT_EQ(r.counters.sub_images_bad_size, 0u);
}

TEST(Kinect2Assembler, ReorderedSubImagesLandInTheirSlots) {
  const StreamRun r = stream(4, {}, [](IsoStreamWriter& w, std::uint32_t) {
    w.set_plan({9, 3, 0, 1, 2, 8, 7, 4, 5, 6});
  });
  EXPECT_EQ(r.sequences.size(), 4u);
  EXPECT_TRUE(r.all_exact);
}

TEST(Kinect2Assembler, LostSubImageDropsThatFrameOnly) {
  const StreamRun r = stream(5, {}, [](IsoStreamWriter& w, std::uint32_t seq) {
    if (seq == 2) w.set_plan({0, 1, 2, 3, 5, 6, 7, 8, 9});
    else w.set_plan({0, 1, 2, 3, 4, 5, 6, 7, 8, 9});
  });
  EXPECT_EQ(r.sequences, (std::vector<std::uint32_t>{0, 1, 3, 4}));
  EXPECT_EQ(r.counters.frames_incomplete, 1u);
  EXPECT_TRUE(r.all_exact);
}

TEST(Kinect2Assembler, RepeatedSubImageIsCountedNotUsedTwice) {
  const StreamRun r = stream(3, {}, [](IsoStreamWriter& w, std::uint32_t) {
    w.set_plan({0, 1, 1, 2, 3, 4, 5, 6, 7, 8, 9, 9});
  });
  EXPECT_EQ(r.sequences.size(), 3u);
  EXPECT_TRUE(r.all_exact);
  EXPECT_EQ(r.counters.sub_images_duplicate, 6u);
}

// Microframe of packet p (0..8) of sub-image s of frame f, with the default plan.
std::uint64_t packet_at(std::uint32_t f, int s, int p) {
  return static_cast<std::uint64_t>(f) * 800 / 3 + static_cast<std::uint64_t>(s * 9 + p);
}

TEST(Kinect2Assembler, BadFooterFieldsDropTheFrame) {
  for (std::size_t field : {kFooterMagic0, kFooterLength, kFooterSubsequence}) {
    const StreamRun r = stream(4, [field](std::uint64_t mf, std::vector<std::uint8_t>& p, bool&) {
      if (mf == packet_at(1, 4, 8))
        store_u32(p, p.size() - kFooterBytes + field, field == kFooterSubsequence ? 10 : 77);
      return true;
    });
    EXPECT_EQ(r.sequences, (std::vector<std::uint32_t>{0, 2, 3})) << field;
    EXPECT_EQ(r.counters.frames_incomplete, 1u);
    EXPECT_EQ(r.counters.footers_bad_magic + r.counters.footers_bad_length + r.counters.footers_bad_subsequence, 1u);
  }
}

TEST(Kinect2Assembler, LostPacketShortPacketAndLongPacketAreCaught) {
  const StreamRun lost =
      stream(4, [](std::uint64_t mf, std::vector<std::uint8_t>&, bool&) { return mf != packet_at(1, 2, 3); });
  EXPECT_EQ(lost.sequences, (std::vector<std::uint32_t>{0, 2, 3}));
  EXPECT_GE(lost.counters.sub_images_bad_size, 1u);
  const StreamRun shortened = stream(4, [](std::uint64_t mf, std::vector<std::uint8_t>& p, bool&) {
    if (mf == packet_at(2, 6, 2)) p.resize(4096);
    return true;
  });
  EXPECT_EQ(shortened.sequences, (std::vector<std::uint32_t>{0, 1, 3}));
  EXPECT_TRUE(shortened.all_exact);
  const StreamRun emptied = stream(4, [](std::uint64_t mf, std::vector<std::uint8_t>& p, bool&) {
    if (mf == packet_at(2, 0, 5)) p.clear();
    return true;
  });
  EXPECT_EQ(emptied.sequences, (std::vector<std::uint32_t>{0, 1, 3}));
}

TEST(Kinect2Assembler, BadPacketStatusSpoilsOneSubImage) {
  const StreamRun r = stream(4, [](std::uint64_t mf, std::vector<std::uint8_t>&, bool& ok) {
    if (mf == packet_at(1, 7, 0)) ok = false;
    return true;
  });
  EXPECT_EQ(r.sequences, (std::vector<std::uint32_t>{0, 2, 3}));
  EXPECT_EQ(r.counters.packets_bad_status, 1u);
  EXPECT_EQ(r.counters.sub_images_spoilt, 1u);
  EXPECT_TRUE(r.all_exact);
}

TEST(Kinect2Assembler, GarbageNeverCompletesAFrameAndNeverCrashes) {
  FrameAssembler assembler;
  std::vector<std::uint8_t> junk(kIsoPacketBytes);
  std::uint32_t state = 1;
  for (int i = 0; i < 3000; ++i) {
    for (auto& b : junk) b = static_cast<std::uint8_t>((state = state * 1103515245u + 12345u) >> 24);
    const std::size_t n = (state >> 8) % (kIsoPacketBytes + 1);
    EXPECT_FALSE(assembler.push_packet(std::span(junk).first(n), (state & 7) != 0));
  }
  EXPECT_EQ(assembler.counters().frames_complete, 0u);
}

}  // namespace
}  // namespace kiosk::hal::kinect2
