// Reading a bundle without trusting it. open() reads only the header, the manifest and the
// signature (bounded: kMaxManifestBytes), checks the signature against the trusted keys before
// it parses the manifest, then checks that the file is exactly as long as the manifest says.
// Blobs are then streamed through a fixed 1 MiB buffer, hashed as they go; a blob is good only
// when stream_blob() returns success, so a caller writes it to a temporary place first.
#pragma once

#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/result.hpp"
#include "update/byte_source.hpp"
#include "update/manifest.hpp"

namespace kiosk::update {

inline constexpr std::size_t kStreamChunkBytes = 1 << 20;

// Receives a blob's bytes in order, chunk by chunk; an error stops the stream.
using BlobSink = std::function<Status(std::span<const std::byte>)>;

struct BundleSummary {
  BundleHeader header{};
  std::string manifest_text;
  bool signed_by_trusted_key = false;
  PublicKey signer{};  // the trusted key that verified it (when signed_by_trusted_key)
};

class BundleReader {
 public:
  // Verifies the signature with any of `trusted` (none given: refused, the bundle is unverifiable).
  static Result<BundleReader> open(std::unique_ptr<ByteSource> source, std::span<const PublicKey> trusted);
  static Result<BundleReader> open_file(const std::string& path, std::span<const PublicKey> trusted);
  // For `bundle info`: parses without a key; signed_by_trusted_key stays false.
  static Result<BundleReader> inspect(std::unique_ptr<ByteSource> source);

  const Manifest& manifest() const { return manifest_; }
  const BundleSummary& summary() const { return summary_; }
  const std::string& name() const { return source_->name(); }

  // Streams blob `index` into `sink` and checks its hash at the end; any error names the blob.
  Status stream_blob(std::size_t index, const BlobSink& sink);
  // Hashes every blob (no sink): the whole bundle is intact when this succeeds.
  Status verify_blobs();

 private:
  static Result<BundleReader> read(std::unique_ptr<ByteSource> source, std::span<const PublicKey> trusted,
                                   bool require_signature);

  std::unique_ptr<ByteSource> source_;
  Manifest manifest_;
  BundleSummary summary_;
  std::vector<std::byte> buffer_;
};

}  // namespace kiosk::update
