// The hash of blob headers and sections (XXH3-64), kept behind one function so the container
// has a single definition of it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace kiosk::blob {

std::uint64_t hash_bytes(std::span<const std::byte> bytes);
// Header (with header_hash read as zero) followed by the section table.
std::uint64_t hash_header_and_table(std::span<const std::byte> header_and_table);

}  // namespace kiosk::blob
