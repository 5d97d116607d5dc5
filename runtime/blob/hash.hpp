// The hash of blob headers and sections (XXH3-64), kept behind one function so the container
// has a single definition of it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "core/resident_window.hpp"

namespace kiosk::blob {

std::uint64_t hash_bytes(std::span<const std::byte> bytes);
// The same hash read in 1 MiB steps, each reported to `window` (bounded residency).
std::uint64_t hash_bytes(std::span<const std::byte> bytes, ResidentWindow* window);
// Header (with header_hash read as zero) followed by the section table.
std::uint64_t hash_header_and_table(std::span<const std::byte> header_and_table);

}  // namespace kiosk::blob
