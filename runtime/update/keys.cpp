#include "update/keys.hpp"

#include <fcntl.h>
#include <sodium.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstring>
#include <filesystem>

#include "core/file_io.hpp"
#include "update/manifest.hpp"

namespace kiosk::update {
namespace {

constexpr const char* kPublicTag = "kiosk-bundle-public-key ";
constexpr const char* kSecretTag = "kiosk-bundle-secret-key ";

template <std::size_t N>
Result<std::array<std::uint8_t, N>> read_key(const std::string& path, const std::string& tag) {
  auto text = read_file_text(path);
  if (!text) return text.error();
  const std::string& t = *text;
  const std::size_t want = tag.size() + 2 * N;
  if (t.size() < want || t.compare(0, tag.size(), tag) != 0 || (t.size() != want && t.substr(want) != "\n"))
    return make_error(path + ": not a key file (expected \"" + tag + "<" + std::to_string(2 * N) + " hex digits>\")");
  std::array<std::uint8_t, N> key{};
  for (std::size_t i = 0; i < N; ++i) {
    const char* p = t.data() + tag.size() + 2 * i;
    unsigned v = 0;
    auto [ptr, ec] = std::from_chars(p, p + 2, v, 16);
    if (ec != std::errc{} || ptr != p + 2) return make_error(path + ": key is not hex");
    key[i] = static_cast<std::uint8_t>(v);
  }
  return key;
}

Status write_new_file(const std::string& path, const std::string& text, mode_t mode) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, mode);
  if (fd < 0) return make_error(path + ": " + std::strerror(errno));
  const bool ok = ::write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size()) && ::fsync(fd) == 0;
  const int err = errno;
  ::close(fd);
  if (!ok) return make_error(path + ": " + std::strerror(err));
  return {};
}

}  // namespace

bool crypto_ready() {
  static const bool ready = sodium_init() >= 0;
  return ready;
}

KeyPair generate_key_pair() {
  KeyPair k;
  crypto_ready();
  crypto_sign_keypair(k.public_key.data(), k.secret_key.data());
  return k;
}

std::string public_key_text(const PublicKey& key) { return kPublicTag + hex(key.data(), key.size()) + "\n"; }
std::string secret_key_text(const SecretKey& key) { return kSecretTag + hex(key.data(), key.size()) + "\n"; }

Result<PublicKey> read_public_key(const std::string& path) { return read_key<kPublicKeyBytes>(path, kPublicTag); }
Result<SecretKey> read_secret_key(const std::string& path) { return read_key<kSecretKeyBytes>(path, kSecretTag); }

Result<std::vector<PublicKey>> read_public_keys(const std::vector<std::string>& paths) {
  std::vector<PublicKey> keys;
  for (const std::string& p : paths) {
    auto k = read_public_key(p);
    if (!k) return k.error();
    keys.push_back(*k);
  }
  return keys;
}

Status write_key_pair(const std::string& dir, const KeyPair& keys) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return make_error(dir + ": " + ec.message());
  const std::string pub = dir + "/bundle.pub", sec = dir + "/bundle.key";
  if (std::filesystem::exists(pub) || std::filesystem::exists(sec))
    return make_error(dir + ": a key pair is already there (bundle.pub / bundle.key); not overwritten");
  if (Status s = write_new_file(sec, secret_key_text(keys.secret_key), 0600); !s) return s;
  return write_new_file(pub, public_key_text(keys.public_key), 0644);
}

std::string key_id(const PublicKey& key) { return hex(key.data(), 8); }

}  // namespace kiosk::update
