#include "blob/hash.hpp"

// The streaming state is a plain struct only with XXH_STATIC_LINKING_ONLY (no allocation).
#define XXH_STATIC_LINKING_ONLY
#include <xxhash.h>

#include <cstring>

#include "blob/format.hpp"

namespace kiosk::blob {

std::uint64_t hash_bytes(std::span<const std::byte> bytes) { return XXH3_64bits(bytes.data(), bytes.size()); }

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
