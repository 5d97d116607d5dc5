// The forward model (§3.4 "synthetic test data"): a depth image in millimetres becomes the raw
// frame a Kinect v2 with the given P0 tables and intrinsics would send, and a raw frame becomes
// the iso packet stream of §3.1 (footers, 8 full packets + 1 short per sub-image, zero-length
// packets for the rest of the 33.3 ms). Used by the emulated device in tests/, the fuzz seeds,
// the benchmarks and `kinect2-probe`; it shares only the bit layout (pixel_layout.hpp) with the
// decoder, the optics are written out again here from the equations.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "hal/kinect2/command_codec.hpp"
#include "hal/kinect2/frame_assembler.hpp"

namespace kiosk::hal::kinect2 {

struct SceneReturn {
  // Raw amplitude of the modulated return: amplitude_at_1m / range_m^2, clamped; the offset is
  // a share of it (the decoder must be blind to it).
  float amplitude_at_1m = 1400.0f;
  float amplitude_min = 40.0f;
  float amplitude_max = 6000.0f;
  float offset_share = 0.25f;
  bool saturate_nearer_than_min = false;  // codes of pixels nearer than 0.3 m saturate
};

class RawFrameEncoder {
 public:
  explicit RawFrameEncoder(const DeviceTables& tables, const SceneReturn& scene = {});
  // depth_mm: kPixels values (0 = nothing returns). Writes sub-images 0..8 of `frame`
  // (sub-image 9, unused by decoders, is left zero).
  void encode(std::span<const std::uint16_t> depth_mm, RawFrame& frame) const;
  // The ray range (mm) whose decode is depth z_mm at pixel i.
  double range_of_depth(std::size_t i, double z_mm) const;

 private:
  std::vector<double> ray_scale_, emitter_term_mm_;
  std::array<std::vector<float>, 3> p0_rad_;
  std::vector<std::uint16_t> code_of_magnitude_;  // 0..16320 -> nearest magnitude code
  SceneReturn scene_;
};

// Device tables as a sensor could have them (tests, emulators, the probe's self-test): firmware
// 4.0.3917.0 in record 3, the serial, intrinsics with Kinect-like distortion, and P0 tables
// that vary smoothly across the image, differ top to bottom and carry per-pixel noise.
DeviceTables make_synthetic_tables(std::uint32_t seed, const std::string& serial);

// One sub-image's 152-byte footer.
std::array<std::uint8_t, kFooterBytes> make_footer(std::uint32_t sequence, std::uint32_t subsequence,
                                                   std::uint32_t device_timestamp);

// The depth endpoint's stream, one iso packet (one 125 us microframe) at a time. Each frame
// starts with its sub-images in `order` (default 0..9, see set_plan) and is padded with
// zero-length packets to 266 or 267 microframes (30 Hz).
class IsoStreamWriter {
 public:
  // next_frame(sequence, frame) fills the frame to send next.
  explicit IsoStreamWriter(std::function<void(std::uint32_t, RawFrame&)> next_frame);
  // Sub-images of the coming frames, in this order (may omit or repeat indices).
  void set_plan(std::vector<int> order) { order_ = std::move(order); }
  // Writes the next packet into out (capacity >= kIsoPacketBytes), returns its length.
  std::size_t next_packet(std::span<std::uint8_t> out);
  // Advances `count` microframes (packets lost on the bus), making only the frame content the
  // stream resumes in.
  void skip_packets(std::uint64_t count, std::span<std::uint8_t> scratch);
  std::uint64_t microframe() const { return microframe_; }
  std::uint32_t frames_started() const { return sequence_; }

 private:
  void start_frame();
  std::function<void(std::uint32_t, RawFrame&)> next_frame_;
  RawFrame frame_;
  std::vector<int> order_;
  std::vector<int> current_order_;
  std::uint64_t microframe_ = 0;
  std::uint64_t frame_end_microframe_ = 0;
  std::uint32_t sequence_ = 0;
  std::size_t order_index_ = 0;
  std::size_t offset_in_sub_image_ = 0;  // bytes of data + footer sent
  std::array<std::uint8_t, kFooterBytes> footer_{};
};

}  // namespace kiosk::hal::kinect2
