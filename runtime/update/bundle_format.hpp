// The content bundle (DESIGN.md §9): what a kiosk accepts as new map + motion content.
//
//   [BundleHeader, 32 bytes][manifest, text][ed25519 signature, 64 bytes][pad to 64]
//   [blob 0][pad to 64][blob 1]...
//
// The signature covers the header and the manifest (ed25519 over those bytes); the manifest
// names every blob's kind, offset, size and BLAKE2b-256 hash, so a verified manifest vouches for
// each blob once its bytes hash right. A reader checks the signature before it parses the
// manifest's values and hashes each blob while it streams it: no blob byte is trusted before its
// hash matched. Blobs sit at 64-byte aligned offsets so a mapped bundle can be validated in
// place (what `bundle verify` does); the file ends exactly where the last blob ends.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace kiosk::update {

inline constexpr char kBundleMagic[8] = {'K', 'I', 'O', 'S', 'K', 'U', 'P', 'D'};
inline constexpr std::uint32_t kBundleFormatVersion = 1;
inline constexpr std::uint32_t kMaxManifestBytes = 16 * 1024;
inline constexpr std::uint32_t kSignatureBytes = 64;  // crypto_sign_BYTES
inline constexpr std::uint32_t kPublicKeyBytes = 32;  // crypto_sign_PUBLICKEYBYTES
inline constexpr std::uint32_t kSecretKeyBytes = 64;  // crypto_sign_SECRETKEYBYTES
inline constexpr std::uint32_t kHashBytes = 32;       // BLAKE2b-256 (crypto_generichash)
inline constexpr std::uint32_t kBlobAlignment = 64;

struct BundleHeader {
  char magic[8];                 // kBundleMagic
  std::uint32_t format_version;  // kBundleFormatVersion
  std::uint32_t manifest_size;   // bytes of manifest text that follow the header
  std::uint32_t signature_size;  // kSignatureBytes; 0 means the bundle was never signed
  std::uint32_t reserved;        // zero
  std::uint64_t payload_offset;  // where blob 0 starts: header + manifest + signature, aligned
};
static_assert(sizeof(BundleHeader) == 32);

using PublicKey = std::array<std::uint8_t, kPublicKeyBytes>;
using SecretKey = std::array<std::uint8_t, kSecretKeyBytes>;
using Hash = std::array<std::uint8_t, kHashBytes>;

inline constexpr std::uint64_t align_up(std::uint64_t n, std::uint64_t a) { return (n + a - 1) / a * a; }

}  // namespace kiosk::update
