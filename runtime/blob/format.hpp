// The on-disk layout of every blob (motion.blob, map.blob): one container, one validator.
//
//   [BlobHeader, 64 bytes][SectionEntry × section_count][pad][section 0][pad][section 1]...
//
// Little-endian, plain-old-data, sections at 64-byte aligned offsets, no pointers (only indices
// and offsets), so a mapped file is used in place with zero copies. header_hash covers the
// header (with header_hash itself read as zero) and the section table; every section carries an
// XXH3-64 hash of its bytes. See DESIGN.md §4.
#pragma once

#include <cstdint>
#include <string>

namespace kiosk::blob {

inline constexpr char kMagic[8] = {'K', 'I', 'O', 'S', 'K', 'B', 'L', 'B'};
inline constexpr std::uint32_t kAlignment = 64;
inline constexpr std::uint32_t kMaxSections = 4096;

// Container format version: a reader refuses a newer major; a newer minor only adds sections.
inline constexpr std::uint16_t kFormatMajor = 1;
inline constexpr std::uint16_t kFormatMinor = 0;

// Four-character codes, e.g. fourcc("MOTN"): the first character is the lowest byte.
constexpr std::uint32_t fourcc(const char (&s)[5]) {
  return std::uint32_t(std::uint8_t(s[0])) | std::uint32_t(std::uint8_t(s[1])) << 8 |
         std::uint32_t(std::uint8_t(s[2])) << 16 | std::uint32_t(std::uint8_t(s[3])) << 24;
}

// "MOTN" for 0x4e544f4d; non-printable bytes become '?'.
std::string fourcc_text(std::uint32_t code);

struct BlobHeader {
  char magic[8];               // kMagic
  std::uint32_t kind;          // fourcc of the blob's kind: "MOTN", "MAP "
  std::uint16_t format_major;  // container version (kFormatMajor when written)
  std::uint16_t format_minor;
  std::uint64_t content_version;  // monotonic per kind; the updater refuses downgrades
  std::uint8_t build_id[16];      // identifies the build that made it (e.g. a hash of inputs)
  std::uint64_t total_size;       // bytes in the whole blob; must equal the file size
  std::uint32_t section_count;
  std::uint32_t reserved;     // zero
  std::uint64_t header_hash;  // XXH3-64 of header (this field zero) + section table
};
static_assert(sizeof(BlobHeader) == 64);

struct SectionEntry {
  std::uint32_t tag;            // fourcc naming the section, unique within a blob
  std::uint32_t reserved;       // zero
  std::uint64_t offset;         // from the start of the blob, a multiple of kAlignment
  std::uint64_t size;           // bytes
  std::uint64_t element_count;  // number of records, as the section's owner defines them
  std::uint64_t hash;           // XXH3-64 of the section's bytes
  std::uint64_t reserved2;      // zero
};
static_assert(sizeof(SectionEntry) == 48);

}  // namespace kiosk::blob
