// The blobs' identity as an operator reads it: each blob's content version (the updater's
// anti-downgrade number) and build id (16 bytes the compiler derives from its inputs), for the
// boot log line, STATUS=, the run report and `--version`.
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "blob/format.hpp"
#include "firmware/guide/content.hpp"

namespace kiosk::firmware {

std::string build_id_hex(std::span<const std::uint8_t, 16> id);  // 32 lowercase hex digits

struct BlobIdentity {
  std::uint64_t content_version = 0;
  std::string build_id;  // hex
};
BlobIdentity blob_identity(const blob::BlobHeader& header);

// "motion v3 build 1a2b…, map v5 build 9f8e…" (full ids).
std::string content_versions_text(const Content& content);
// "motion v3, map v5": short, for STATUS=.
std::string content_versions_short(const Content& content);

}  // namespace kiosk::firmware
