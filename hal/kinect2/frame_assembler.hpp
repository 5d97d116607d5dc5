// Frame assembly from the depth endpoint's iso packets (§3.1): sub-images of 298 496 bytes,
// each followed by a 152-byte footer that ends at the end of a packet. A zero-length packet
// resynchronises; a packet with a bad iso status spoils the sub-image it belongs to (the rest
// of it is skipped up to the next short or empty packet). Footers are checked (magic 0, length,
// subsequence < 10); each sub-image lands at subsequence * 298 496 in the frame; a frame is
// complete when all ten subsequences of one sequence arrived, and a frame left incomplete when
// the next sequence starts is dropped and counted. Pure: no I/O, no allocation after
// construction; fuzzed (tests/fuzz/kinect2_frame).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "hal/kinect2/protocol.hpp"

namespace kiosk::hal::kinect2 {

// A complete frame, footers stripped, with a few spare bytes after the last sub-image (the
// unpacker reads one word past a row's end).
struct RawFrame {
  static constexpr std::size_t kPaddingBytes = 8;
  std::vector<std::uint8_t> bytes;  // kRawFrameBytes + kPaddingBytes
  std::uint32_t sequence = 0;
  std::uint32_t device_timestamp = 0;  // footer of subsequence 0, 0.125 ms ticks
  RawFrame() : bytes(kRawFrameBytes + kPaddingBytes, 0) {}
  std::span<const std::uint8_t> sub_image(int index) const {
    return {bytes.data() + static_cast<std::size_t>(index) * kSubImageBytes, kSubImageBytes};
  }
};

struct AssemblerCounters {
  std::uint64_t packets = 0;
  std::uint64_t packets_empty = 0;
  std::uint64_t packets_bad_status = 0;   // iso status not COMPLETED
  std::uint64_t sub_images = 0;           // accepted into a frame
  std::uint64_t sub_images_bad_size = 0;  // data + footer not 298 648 bytes (lost/short/long packets)
  std::uint64_t sub_images_spoilt = 0;    // skipped after a bad packet status
  std::uint64_t footers_bad_magic = 0;
  std::uint64_t footers_bad_length = 0;
  std::uint64_t footers_bad_subsequence = 0;
  std::uint64_t sub_images_duplicate = 0;  // a subsequence seen twice in one frame
  std::uint64_t frames_complete = 0;
  std::uint64_t frames_incomplete = 0;  // dropped: not all ten sub-images arrived
};

class FrameAssembler {
 public:
  // packet_capacity: the iso packet length the transfers were set up with; a non-empty packet
  // shorter than that ends a sub-image.
  explicit FrameAssembler(std::size_t packet_capacity = kIsoPacketBytes);

  // One iso packet. True when it completed a frame: take it with exchange() before the next push.
  bool push_packet(std::span<const std::uint8_t> data, bool status_ok);
  // Swaps the completed frame with `spare` (any RawFrame; it becomes the next frame's buffer).
  void exchange(RawFrame& spare);

  const AssemblerCounters& counters() const { return counters_; }
  void reset();  // forget the frame in progress (after a stream restart)

 private:
  void append(std::span<const std::uint8_t> data);
  void start_sub_image();
  void finish_sub_image();
  bool accept_footer();
  std::uint8_t* target_data();

  std::size_t packet_capacity_;
  RawFrame frame_;
  std::vector<std::uint8_t> scratch_;  // a sub-image whose expected slot is taken
  std::array<std::uint8_t, kFooterBytes> footer_{};
  std::size_t accumulated_ = 0;  // bytes of the current sub-image + footer
  int target_slot_ = 0;          // 0..9, or -1 for scratch_
  int last_subsequence_ = -1;
  bool spoilt_ = false;
  bool have_sequence_ = false;
  bool emitted_ = false;
  std::uint32_t sequence_ = 0;
  std::uint16_t mask_ = 0;
  AssemblerCounters counters_;
};

}  // namespace kiosk::hal::kinect2
