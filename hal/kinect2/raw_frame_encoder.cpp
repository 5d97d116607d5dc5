#include "hal/kinect2/raw_frame_encoder.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>

#include "hal/kinect2/bytes.hpp"
#include "hal/kinect2/depth_decoder.hpp"
#include "hal/kinect2/pixel_layout.hpp"

namespace kiosk::hal::kinect2 {

namespace {

constexpr double kSpeedOfLightMmPerS = 3e11;  // the sheet computes with c = 3e8 m/s
constexpr std::array<double, 3> kFrequencyHz = {80e6, 16e6, 120e6};
// cos and sin of the phase steps 0, 120, 240 degrees.
constexpr std::array<double, 3> kStepCos = {1.0, -0.5, -0.5};
constexpr std::array<double, 3> kStepSin = {0.0, 0.86602540378443865, -0.86602540378443865};

void put_code(std::uint8_t* row, int x, std::uint16_t code) {
  const int bit = 11 * packed_slot(x);
  const int word = bit >> 4, shift = bit & 15;
  const std::uint32_t v = static_cast<std::uint32_t>(code) << shift;
  std::uint16_t lo, hi;
  std::memcpy(&lo, row + 2 * word, 2);
  lo = static_cast<std::uint16_t>(lo | (v & 0xFFFF));
  std::memcpy(row + 2 * word, &lo, 2);
  if ((v >> 16) != 0) {
    std::memcpy(&hi, row + 2 * word + 2, 2);
    hi = static_cast<std::uint16_t>(hi | (v >> 16));
    std::memcpy(row + 2 * word + 2, &hi, 2);
  }
}

}  // namespace

RawFrameEncoder::RawFrameEncoder(const DeviceTables& tables, const SceneReturn& scene) : scene_(scene) {
  const UndistortedRays rays = undistort_pixels(tables.params);
  ray_scale_.resize(kPixels);
  emitter_term_mm_.resize(kPixels);
  for (std::size_t i = 0; i < kPixels; ++i) {
    const double xu = rays.xu[i], yu = rays.yu[i];
    ray_scale_[i] = std::sqrt(xu * xu + yu * yu + 1.0);
    emitter_term_mm_[i] = 22.5 * xu;
  }
  for (std::size_t k = 0; k < 3; ++k) {
    p0_rad_[k].resize(kPixels);
    for (std::size_t i = 0; i < kPixels; ++i)
      p0_rad_[k][i] = static_cast<float>(-static_cast<double>(tables.p0.table[k][i]) * 0.000031 * std::numbers::pi);
  }
  // Nearest code for every magnitude.
  code_of_magnitude_.resize(kMaxMagnitude + 1);
  int code = 0;
  for (int m = 0; m <= kMaxMagnitude; ++m) {
    while (code < 1023 && std::abs(companded_magnitude(code + 1) - m) <= std::abs(companded_magnitude(code) - m))
      ++code;
    code_of_magnitude_[static_cast<std::size_t>(m)] = static_cast<std::uint16_t>(code);
  }
}

// z = r^2 / (r s - e)  <=>  r^2 - z s r + z e = 0; the root near z s.
double RawFrameEncoder::range_of_depth(std::size_t i, double z_mm) const {
  const double s = ray_scale_[i], e = emitter_term_mm_[i];
  return 0.5 * (z_mm * s + std::sqrt(std::max(0.0, z_mm * z_mm * s * s - 4.0 * z_mm * e)));
}

void RawFrameEncoder::encode(std::span<const std::uint16_t> depth_mm, RawFrame& frame) const {
  std::fill(frame.bytes.begin(), frame.bytes.end(), 0);
  for (int y = 0; y < kHeight; ++y) {
    const std::size_t row_offset = static_cast<std::size_t>(stored_row(y)) * kRowBytes;
    for (int x = 0; x < kWidth; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * kWidth + static_cast<std::size_t>(x);
      const double r = depth_mm[i] > 0 ? range_of_depth(i, depth_mm[i]) : 0.0;
      const double r_m = r / 1000.0;
      const bool saturated = scene_.saturate_nearer_than_min && depth_mm[i] > 0 && depth_mm[i] < 300;
      const double amplitude =
          depth_mm[i] == 0
              ? 0.0
              : std::clamp(static_cast<double>(scene_.amplitude_at_1m) / std::max(r_m * r_m, 1e-6),
                           static_cast<double>(scene_.amplitude_min), static_cast<double>(scene_.amplitude_max));
      for (std::size_t k = 0; k < 3; ++k) {
        // m_j = B + A cos(psi + theta_j), psi = phase + p0': one sincos per frequency.
        const double psi = 2.0 * std::numbers::pi * r / (kSpeedOfLightMmPerS / (2.0 * kFrequencyHz[k])) + p0_rad_[k][i];
        const double c = std::cos(psi), sn = std::sin(psi);
        for (std::size_t j = 0; j < 3; ++j) {
          std::uint16_t code = kSaturatedCode;
          if (!saturated) {
            const double m = amplitude * (scene_.offset_share + c * kStepCos[j] - sn * kStepSin[j]);
            const int mag = std::min(kMaxMagnitude, static_cast<int>(std::lround(std::fabs(m))));
            const std::uint16_t cm = code_of_magnitude_[static_cast<std::size_t>(mag)];
            code = (m < 0 && cm != 0) ? static_cast<std::uint16_t>(cm | 1024) : cm;
          }
          std::uint8_t* row =
              frame.bytes.data() +
              static_cast<std::size_t>(sub_image_of(static_cast<int>(k), static_cast<int>(j))) * kSubImageBytes +
              row_offset;
          put_code(row, x, code);
        }
      }
    }
  }
}

DeviceTables make_synthetic_tables(std::uint32_t seed, const std::string& serial) {
  DeviceTables t;
  for (std::uint32_t i = 0; i < kMaxFirmwareRecords; ++i)
    t.firmware.records.push_back({static_cast<std::uint16_t>(i == kMainFirmwareRecord ? 4 : 1), 0,
                                  i == kMainFirmwareRecord ? 3917u : 100 + i, 0});
  t.serial = serial;
  const float jitter = static_cast<float>(seed % 7) * 0.3f;
  t.params = {366.3f + jitter, 366.1f + jitter, 258.4f, 206.9f, 0.0892f, -0.2716f, 0.1019f, 0.0004f, -0.0003f};
  std::uint32_t state = seed * 2654435761u + 12345u;
  for (std::size_t k = 0; k < 3; ++k) {
    t.p0.table[k].resize(kPixels);
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x) {
        state = state * 1664525u + 1013904223u;
        const double smooth = 20000.0 + 9000.0 * std::sin(x / 47.0 + static_cast<double>(k)) + 7000.0 * y / kHeight +
                              3000.0 * std::cos(y / 31.0 * static_cast<double>(k + 1));
        t.p0.table[k][static_cast<std::size_t>(y) * kWidth + static_cast<std::size_t>(x)] =
            static_cast<std::uint16_t>(smooth + (state >> 24));
      }
  }
  return t;
}

std::array<std::uint8_t, kFooterBytes> make_footer(std::uint32_t sequence, std::uint32_t subsequence,
                                                   std::uint32_t device_timestamp) {
  std::array<std::uint8_t, kFooterBytes> f{};
  store_u32(f, kFooterMagic0, 0);
  store_u32(f, 4, 0x00000009);
  store_u32(f, kFooterTimestamp, device_timestamp);
  store_u32(f, kFooterSequence, sequence);
  store_u32(f, kFooterSubsequence, subsequence);
  store_u32(f, kFooterLength, static_cast<std::uint32_t>(kSubImageBytes));
  return f;
}

IsoStreamWriter::IsoStreamWriter(std::function<void(std::uint32_t, RawFrame&)> next_frame)
    : next_frame_(std::move(next_frame)), order_{0, 1, 2, 3, 4, 5, 6, 7, 8, 9} {
  order_index_ = current_order_.size();
}

void IsoStreamWriter::start_frame() {
  next_frame_(sequence_, frame_);
  current_order_ = order_;
  order_index_ = 0;
  offset_in_sub_image_ = 0;
  // 30 Hz in 125 us microframes: 266.67 per frame.
  frame_end_microframe_ = (static_cast<std::uint64_t>(sequence_) + 1) * 800 / 3;
  ++sequence_;
}

void IsoStreamWriter::skip_packets(std::uint64_t count, std::span<std::uint8_t> scratch) {
  const std::uint64_t target = microframe_ + count;
  // Whole frames (and the rest of the current one) are skipped without making their content.
  for (;;) {
    if (microframe_ >= frame_end_microframe_) {
      const std::uint64_t next_end = (static_cast<std::uint64_t>(sequence_) + 1) * 800 / 3;
      if (next_end > target) break;
      ++sequence_;
      microframe_ = frame_end_microframe_ = next_end;
      order_index_ = current_order_.size();
    } else {
      if (frame_end_microframe_ > target) break;
      microframe_ = frame_end_microframe_;
    }
  }
  while (microframe_ < target) next_packet(scratch);
}

std::size_t IsoStreamWriter::next_packet(std::span<std::uint8_t> out) {
  if (microframe_ >= frame_end_microframe_) start_frame();
  ++microframe_;
  if (order_index_ >= current_order_.size()) return 0;
  const int sub = current_order_[order_index_];
  if (offset_in_sub_image_ == 0) {
    const std::uint32_t ticks = static_cast<std::uint32_t>((sequence_ - 1) * 800 / 3);
    footer_ = make_footer(sequence_ - 1, static_cast<std::uint32_t>(sub), ticks);
  }
  const std::size_t n = std::min(kIsoPacketBytes, kSubImageWithFooterBytes - offset_in_sub_image_);
  std::size_t written = 0;
  if (offset_in_sub_image_ < kSubImageBytes) {
    const std::size_t data = std::min(n, kSubImageBytes - offset_in_sub_image_);
    std::memcpy(out.data(), frame_.bytes.data() + static_cast<std::size_t>(sub) * kSubImageBytes + offset_in_sub_image_,
                data);
    written = data;
  }
  if (written < n) {
    const std::size_t footer_at = offset_in_sub_image_ + written - kSubImageBytes;
    std::memcpy(out.data() + written, footer_.data() + footer_at, n - written);
  }
  offset_in_sub_image_ += n;
  if (offset_in_sub_image_ == kSubImageWithFooterBytes) {
    offset_in_sub_image_ = 0;
    ++order_index_;
  }
  return n;
}

}  // namespace kiosk::hal::kinect2
