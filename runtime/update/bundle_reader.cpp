#include "update/bundle_reader.hpp"

#include <sodium.h>

#include <cstring>

#include "update/keys.hpp"

namespace kiosk::update {
namespace {

Status check_header(const BundleHeader& h, const std::string& name, bool require_signature) {
  if (std::memcmp(h.magic, kBundleMagic, sizeof h.magic) != 0)
    return make_error(name + ": not a content bundle (bad magic)");
  if (h.format_version != kBundleFormatVersion)
    return make_error(name + ": bundle format " + std::to_string(h.format_version) + ", this reader understands " +
                      std::to_string(kBundleFormatVersion));
  if (h.manifest_size == 0 || h.manifest_size > kMaxManifestBytes)
    return make_error(name + ": manifest size " + std::to_string(h.manifest_size) + " out of range");
  if (h.signature_size == 0 && require_signature) return make_error(name + ": bundle is not signed");
  if (h.signature_size != 0 && h.signature_size != kSignatureBytes)
    return make_error(name + ": signature size " + std::to_string(h.signature_size) + ", expected 64");
  if (h.reserved != 0) return make_error(name + ": reserved header field is not zero");
  const std::uint64_t expected = align_up(sizeof(BundleHeader) + h.manifest_size + h.signature_size, kBlobAlignment);
  if (h.payload_offset != expected) return make_error(name + ": payload offset disagrees with the header sizes");
  return {};
}

// Which trusted key made `signature` over `signed_bytes`, if any.
const PublicKey* find_signer(std::span<const std::byte> signed_bytes, const std::uint8_t* signature,
                             std::span<const PublicKey> trusted) {
  for (const PublicKey& key : trusted)
    if (crypto_sign_verify_detached(signature, reinterpret_cast<const unsigned char*>(signed_bytes.data()),
                                    signed_bytes.size(), key.data()) == 0)
      return &key;
  return nullptr;
}

}  // namespace

Result<BundleReader> BundleReader::open(std::unique_ptr<ByteSource> source, std::span<const PublicKey> trusted) {
  return read(std::move(source), trusted, true);
}

Result<BundleReader> BundleReader::open_file(const std::string& path, std::span<const PublicKey> trusted) {
  auto file = FileSource::open(path);
  if (!file) return file.error();
  return open(std::make_unique<FileSource>(std::move(*file)), trusted);
}

Result<BundleReader> BundleReader::inspect(std::unique_ptr<ByteSource> source) {
  return read(std::move(source), {}, false);
}

Result<BundleReader> BundleReader::read(std::unique_ptr<ByteSource> source, std::span<const PublicKey> trusted,
                                        bool require_signature) {
  if (!crypto_ready()) return make_error("libsodium could not be initialised");
  const std::string& name = source->name();
  BundleReader r;
  BundleHeader& h = r.summary_.header;
  if (source->size() < sizeof h)
    return make_error(name + ": truncated (" + std::to_string(source->size()) + " bytes, no header)");
  if (Status s = source->read_at(0, std::as_writable_bytes(std::span(&h, 1))); !s) return s.error();
  if (Status s = check_header(h, name, require_signature); !s) return s.error();
  if (source->size() < h.payload_offset) return make_error(name + ": truncated inside the manifest or signature");
  std::vector<std::byte> head(h.payload_offset);
  if (Status s = source->read_at(0, head); !s) return s.error();
  for (std::size_t i = sizeof h + h.manifest_size + h.signature_size; i < head.size(); ++i)
    if (head[i] != std::byte{0}) return make_error(name + ": padding before the first blob is not zero");
  const std::span<const std::byte> signed_bytes(head.data(), sizeof h + h.manifest_size);
  if (require_signature) {
    if (trusted.empty()) return make_error(name + ": no trusted key to check the signature with");
    const auto* sig = reinterpret_cast<const std::uint8_t*>(head.data() + signed_bytes.size());
    const PublicKey* signer = find_signer(signed_bytes, sig, trusted);
    if (!signer)
      return make_error(name + ": signature does not match any trusted key (tampered or signed by another key)");
    r.summary_.signed_by_trusted_key = true;
    r.summary_.signer = *signer;
  }
  r.summary_.manifest_text.assign(reinterpret_cast<const char*>(head.data() + sizeof h), h.manifest_size);
  auto manifest = parse_manifest(r.summary_.manifest_text, h.payload_offset, name);
  if (!manifest) return manifest.error();
  r.manifest_ = std::move(*manifest);
  const ManifestBlob& last = r.manifest_.blobs.back();
  const std::uint64_t end = last.offset + last.size;
  if (source->size() < end)
    return make_error(name + ": truncated: " + std::to_string(source->size()) + " bytes, the manifest says " +
                      std::to_string(end));
  if (source->size() > end)
    return make_error(name + ": " + std::to_string(source->size() - end) + " bytes after the last blob");
  r.source_ = std::move(source);
  r.buffer_.resize(kStreamChunkBytes);
  return r;
}

Status BundleReader::stream_blob(std::size_t index, const BlobSink& sink) {
  const ManifestBlob& b = manifest_.blobs.at(index);
  const std::string what = name() + ": " + blob_kind_name(b.kind) + " blob";
  crypto_generichash_state state;
  crypto_generichash_init(&state, nullptr, 0, kHashBytes);
  for (std::uint64_t done = 0; done < b.size;) {
    const std::size_t n = static_cast<std::size_t>(std::min<std::uint64_t>(buffer_.size(), b.size - done));
    const std::span<std::byte> chunk(buffer_.data(), n);
    if (Status s = source_->read_at(b.offset + done, chunk); !s) return make_error(what + ": " + s.error().message);
    crypto_generichash_update(&state, reinterpret_cast<const unsigned char*>(chunk.data()), n);
    if (sink)
      if (Status s = sink(chunk); !s) return s;
    done += n;
  }
  // The few bytes up to the next blob are not hashed: they must be zero.
  const std::uint64_t end = b.offset + b.size;
  const std::uint64_t padding = index + 1 < manifest_.blobs.size() ? manifest_.blobs[index + 1].offset - end : 0;
  std::array<std::byte, kBlobAlignment> pad{};
  if (Status s = source_->read_at(end, std::span(pad.data(), padding)); !s)
    return make_error(what + ": " + s.error().message);
  for (std::uint64_t i = 0; i < padding; ++i)
    if (pad[i] != std::byte{0}) return make_error(what + ": padding after it is not zero");
  Hash got{};
  crypto_generichash_final(&state, got.data(), got.size());
  if (sodium_memcmp(got.data(), b.hash.data(), got.size()) != 0)
    return make_error(what + ": hash mismatch (tampered or damaged)");
  return {};
}

Status BundleReader::verify_blobs() {
  for (std::size_t i = 0; i < manifest_.blobs.size(); ++i)
    if (Status s = stream_blob(i, nullptr); !s) return s;
  return {};
}

}  // namespace kiosk::update
