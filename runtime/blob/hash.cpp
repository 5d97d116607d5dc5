#include "blob/hash.hpp"

// The streaming state is a plain struct only with XXH_STATIC_LINKING_ONLY (no allocation).
#define XXH_STATIC_LINKING_ONLY
#include <xxhash.h>

#include <algorithm>
#include <cstring>

#include "blob/format.hpp"

namespace kiosk::blob {

std::uint64_t hash_bytes(std::span<const std::byte> bytes) { return XXH3_64bits(bytes.data(), bytes.size()); }

std::uint64_t hash_bytes(std::span<const std::byte> bytes, ResidentWindow* window) {
  if (window == nullptr) return hash_bytes(bytes);
  constexpr std::size_t kStep = std::size_t{1} << 20;
  XXH3_state_t state;
  XXH3_64bits_reset(&state);
  for (std::size_t at = 0; at < bytes.size(); at += kStep) {
    const std::size_t n = std::min(kStep, bytes.size() - at);
    XXH3_64bits_update(&state, bytes.data() + at, n);
    window->advance(n);
  }
  return XXH3_64bits_digest(&state);
}

std::uint64_t hash_header_and_table(std::span<const std::byte> header_and_table) {
  XXH3_state_t state;
  XXH3_64bits_reset(&state);
  BlobHeader header;
  std::memcpy(&header, header_and_table.data(), sizeof header);
  header.header_hash = 0;
  XXH3_64bits_update(&state, &header, sizeof header);
  auto table = header_and_table.subspan(sizeof header);
  XXH3_64bits_update(&state, table.data(), table.size());
  return XXH3_64bits_digest(&state);
}

}  // namespace kiosk::blob
