// Unpacking one frame's joint rotations from QFRM (the format is described at JointQuant in
// motion_format.hpp). Inline and allocation-free: this runs every tick.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <span>

#include "motion/motion_format.hpp"

namespace kiosk::motion {

// Reads `bits` (<= 32) bits starting at absolute bit `position`, least significant bit first.
// The caller guarantees 8 readable bytes from position / 8 (kFramePaddingBytes).
inline std::uint32_t read_bits(const std::uint8_t* data, std::uint64_t position, unsigned bits) {
  if (bits == 0) return 0;
  std::uint64_t word = 0;
  std::memcpy(&word, data + position / 8, sizeof(word));  // little-endian host (static_assert'ed in .cpp)
  word >>= position % 8;
  return static_cast<std::uint32_t>(word & ((std::uint64_t{1} << bits) - 1));
}

// Decodes one joint's rotation from a frame's bits (frame_bits_begin = frame * stride * 8).
inline Eigen::Quaternionf decode_joint_rotation(const JointQuant& q, const std::uint8_t* frames,
                                                std::uint64_t frame_bits_begin) {
  std::uint64_t pos = frame_bits_begin + q.bit_offset;
  unsigned index = q.fixed_index;
  if (q.index_bits != 0) {
    index = read_bits(frames, pos, q.index_bits);
    pos += q.index_bits;
  }
  float c[4];
  float sum_sq = 0.0f;
  int slot = 0;
  for (unsigned i = 0; i < 4; ++i) {
    if (i == index) continue;
    const unsigned bits = q.component_bits[slot];
    const auto raw = static_cast<float>(read_bits(frames, pos, bits));
    pos += bits;
    c[i] = q.lo[index][slot] + raw * q.step[index][slot];
    sum_sq += c[i] * c[i];
    ++slot;
  }
  c[index] = std::sqrt(std::fmax(0.0f, 1.0f - sum_sq));
  Eigen::Quaternionf out(c[3], c[0], c[1], c[2]);  // (w, x, y, z)
  out.normalize();
  return out;
}

// All joints of one frame; out.size() >= quant.size().
inline void decode_frame_rotations(std::span<const JointQuant> quant, const std::uint8_t* frames,
                                   std::uint32_t frame_stride_bytes, std::uint32_t frame,
                                   std::span<Eigen::Quaternionf> out) {
  const std::uint64_t begin = std::uint64_t{frame} * frame_stride_bytes * 8;
  for (std::size_t j = 0; j < quant.size(); ++j) out[j] = decode_joint_rotation(quant[j], frames, begin);
}

}  // namespace kiosk::motion
