// Little-endian reads and writes of protocol fields (all multi-byte fields are LE, §0).
#pragma once

#include <cstdint>
#include <cstring>
#include <span>

namespace kiosk::hal::kinect2 {

inline std::uint32_t load_u32(std::span<const std::uint8_t> bytes, std::size_t offset) {
  return static_cast<std::uint32_t>(bytes[offset]) | static_cast<std::uint32_t>(bytes[offset + 1]) << 8 |
         static_cast<std::uint32_t>(bytes[offset + 2]) << 16 | static_cast<std::uint32_t>(bytes[offset + 3]) << 24;
}

inline std::uint16_t load_u16(std::span<const std::uint8_t> bytes, std::size_t offset) {
  return static_cast<std::uint16_t>(bytes[offset] | bytes[offset + 1] << 8);
}

inline float load_f32(std::span<const std::uint8_t> bytes, std::size_t offset) {
  const std::uint32_t bits = load_u32(bytes, offset);
  float value;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

inline void store_u32(std::span<std::uint8_t> bytes, std::size_t offset, std::uint32_t value) {
  bytes[offset] = static_cast<std::uint8_t>(value);
  bytes[offset + 1] = static_cast<std::uint8_t>(value >> 8);
  bytes[offset + 2] = static_cast<std::uint8_t>(value >> 16);
  bytes[offset + 3] = static_cast<std::uint8_t>(value >> 24);
}

inline void store_u16(std::span<std::uint8_t> bytes, std::size_t offset, std::uint16_t value) {
  bytes[offset] = static_cast<std::uint8_t>(value);
  bytes[offset + 1] = static_cast<std::uint8_t>(value >> 8);
}

inline void store_f32(std::span<std::uint8_t> bytes, std::size_t offset, float value) {
  std::uint32_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  store_u32(bytes, offset, bits);
}

}  // namespace kiosk::hal::kinect2
