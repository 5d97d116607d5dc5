// Making a bundle (tools/bundle and tests): hashes each blob file while reading it, lays out the
// header and manifest, signs them and writes the whole bundle through a temporary file, fsync
// and rename. Memory stays bounded (a 1 MiB copy buffer) whatever the blob sizes.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/result.hpp"
#include "update/manifest.hpp"

namespace kiosk::update {

struct BundleInput {
  BlobKind kind = BlobKind::motion;
  std::string path;
};

struct BundleSpec {
  std::uint64_t content_version = 0;
  FirmwareVersion min_firmware;
  std::string created;  // empty: now (UTC)
  bool rollback = false;
  std::vector<BundleInput> blobs;
  // nullopt only for tests of the "not signed" refusal.
  std::optional<SecretKey> key;
};

// Returns the manifest written.
Result<Manifest> write_bundle(const BundleSpec& spec, const std::string& out_path);

std::string utc_now_iso8601();

}  // namespace kiosk::update
