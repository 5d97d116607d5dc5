// The bundle manifest: a few lines of text, strict order, unknown keys refused.
//
//   kiosk-content-bundle 1
//   content-version 7
//   min-firmware 1.2.0
//   created 2026-12-21T13:40:00Z
//   rollback no
//   blob motion OFFSET SIZE blake2b-256 HEX
//   blob map OFFSET SIZE blake2b-256 HEX
//   [blob poster OFFSET SIZE blake2b-256 HEX]
//
// A bundle carries one complete content: exactly one motion and one map blob, optionally the
// poster image; the installer writes them as motion.blob, map.blob, poster.png.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/result.hpp"
#include "update/bundle_format.hpp"
#include "update/firmware_version.hpp"

namespace kiosk::update {

enum class BlobKind { motion, map, poster };

const char* blob_kind_name(BlobKind kind);
// The file a slot stores the blob as: motion.blob, map.blob, poster.png.
const char* blob_file_name(BlobKind kind);

struct ManifestBlob {
  BlobKind kind = BlobKind::motion;
  std::uint64_t offset = 0;  // from the start of the bundle, a multiple of kBlobAlignment
  std::uint64_t size = 0;
  Hash hash{};
};

struct Manifest {
  std::uint64_t content_version = 0;  // >= 1, compared for anti-downgrade
  FirmwareVersion min_firmware;       // the oldest firmware that may run this content
  std::string created;                // UTC, ISO 8601 ("2026-12-21T13:40:00Z")
  bool rollback = false;              // signed as an explicit rollback (may lower the version)
  std::vector<ManifestBlob> blobs;

  const ManifestBlob* find(BlobKind kind) const;
};

std::string format_manifest(const Manifest& manifest);
// Parses and checks the text (never trusts it: every number bounded, every line known). `name`
// prefixes errors. payload_offset is where blobs may start; the blobs must follow each other at
// aligned offsets from there.
Result<Manifest> parse_manifest(std::string_view text, std::uint64_t payload_offset, const std::string& name);

std::string hex(const std::uint8_t* bytes, std::size_t n);

}  // namespace kiosk::update
