// ed25519 key files (libsodium): one line of text each, so a key pasted into a board's folder
// or a CI secret is easy to check by eye.
//
//   public key file:  "kiosk-bundle-public-key <64 hex>\n"
//   secret key file:  "kiosk-bundle-secret-key <128 hex>\n"   (written with mode 0600)
#pragma once

#include <string>
#include <vector>

#include "core/result.hpp"
#include "update/bundle_format.hpp"

namespace kiosk::update {

struct KeyPair {
  PublicKey public_key{};
  SecretKey secret_key{};
};

// Initialises libsodium once; false when it cannot (then nothing here works).
bool crypto_ready();

KeyPair generate_key_pair();
std::string public_key_text(const PublicKey& key);
std::string secret_key_text(const SecretKey& key);

Result<PublicKey> read_public_key(const std::string& path);
Result<SecretKey> read_secret_key(const std::string& path);
Result<std::vector<PublicKey>> read_public_keys(const std::vector<std::string>& paths);

// Writes DIR/bundle.pub and DIR/bundle.key (0600, refused when either exists).
Status write_key_pair(const std::string& dir, const KeyPair& keys);

// The first 8 bytes of the public key as hex: how `bundle info` and the status name a key.
std::string key_id(const PublicKey& key);

}  // namespace kiosk::update
