#include "update/bundle_writer.hpp"

#include <fcntl.h>
#include <sodium.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>

#include "update/byte_source.hpp"
#include "update/keys.hpp"

namespace kiosk::update {
namespace {

Result<Hash> hash_file(FileSource& file, std::vector<std::byte>& buffer) {
  crypto_generichash_state state;
  crypto_generichash_init(&state, nullptr, 0, kHashBytes);
  for (std::uint64_t done = 0; done < file.size();) {
    const auto n = static_cast<std::size_t>(std::min<std::uint64_t>(buffer.size(), file.size() - done));
    if (Status s = file.read_at(done, std::span(buffer.data(), n)); !s) return s.error();
    crypto_generichash_update(&state, reinterpret_cast<const unsigned char*>(buffer.data()), n);
    done += n;
  }
  Hash h{};
  crypto_generichash_final(&state, h.data(), h.size());
  return h;
}

class OutFile {
 public:
  explicit OutFile(std::string path) : path_(std::move(path)), tmp_(path_ + ".tmp." + std::to_string(::getpid())) {
    fd_ = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  }
  ~OutFile() {
    if (fd_ >= 0) ::close(fd_);
    if (!committed_) ::unlink(tmp_.c_str());
  }
  Status opened() const { return fd_ >= 0 ? Status{} : fail(); }
  Status write(std::span<const std::byte> bytes) {
    for (std::size_t done = 0; done < bytes.size();) {
      const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) return fail();
      done += static_cast<std::size_t>(n);
    }
    return {};
  }
  Status pad_to(std::uint64_t offset, std::uint64_t& at) {
    static constexpr std::byte zeros[kBlobAlignment] = {};
    if (offset - at > kBlobAlignment) return make_error(path_ + ": internal layout error");
    if (Status s = write(std::span(zeros, offset - at)); !s) return s;
    at = offset;
    return {};
  }
  Status commit() {
    if (::fsync(fd_) != 0) return fail();
    ::close(fd_);
    fd_ = -1;
    if (::rename(tmp_.c_str(), path_.c_str()) != 0) return fail();
    committed_ = true;
    return {};
  }

 private:
  Status fail() const { return make_error(path_ + ": " + std::strerror(errno)); }
  std::string path_, tmp_;
  int fd_ = -1;
  bool committed_ = false;
};

}  // namespace

std::string utc_now_iso8601() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return text;
}

Result<Manifest> write_bundle(const BundleSpec& spec, const std::string& out_path) {
  if (!crypto_ready()) return make_error("libsodium could not be initialised");
  std::vector<std::byte> buffer(1 << 20);
  std::vector<FileSource> files;
  Manifest m;
  m.content_version = spec.content_version;
  m.min_firmware = spec.min_firmware;
  m.created = spec.created.empty() ? utc_now_iso8601() : spec.created;
  m.rollback = spec.rollback;
  for (const BundleInput& in : spec.blobs) {
    auto file = FileSource::open(in.path);
    if (!file) return file.error();
    if (file->size() == 0) return make_error(in.path + ": empty");
    auto hash = hash_file(*file, buffer);
    if (!hash) return hash.error();
    m.blobs.push_back({in.kind, 0, file->size(), *hash});
    files.push_back(std::move(*file));
  }
  // Offsets depend on the manifest's length, which depends on the offsets' digits: iterate to
  // a fixed point (two rounds at most in practice).
  BundleHeader h{};
  std::memcpy(h.magic, kBundleMagic, sizeof h.magic);
  h.format_version = kBundleFormatVersion;
  h.signature_size = spec.key ? kSignatureBytes : 0;
  std::string text;
  for (int round = 0; round < 8; ++round) {
    text = format_manifest(m);
    h.manifest_size = static_cast<std::uint32_t>(text.size());
    h.payload_offset = align_up(sizeof h + h.manifest_size + h.signature_size, kBlobAlignment);
    std::uint64_t at = h.payload_offset;
    bool moved = false;
    for (ManifestBlob& b : m.blobs) {
      moved |= b.offset != at;
      b.offset = at;
      at = align_up(at + b.size, kBlobAlignment);
    }
    if (!moved) break;
  }
  if (text.size() > kMaxManifestBytes) return make_error(out_path + ": manifest too long");
  if (auto check = parse_manifest(text, h.payload_offset, out_path); !check) return check.error();
  std::vector<std::byte> head(sizeof h + text.size());
  std::memcpy(head.data(), &h, sizeof h);
  std::memcpy(head.data() + sizeof h, text.data(), text.size());
  OutFile out(out_path);
  if (Status s = out.opened(); !s) return s.error();
  if (Status s = out.write(head); !s) return s.error();
  std::uint64_t at = head.size();
  if (spec.key) {
    std::array<std::byte, kSignatureBytes> sig{};
    crypto_sign_detached(reinterpret_cast<unsigned char*>(sig.data()), nullptr,
                         reinterpret_cast<const unsigned char*>(head.data()), head.size(), spec.key->data());
    if (Status s = out.write(sig); !s) return s.error();
    at += sig.size();
  }
  for (std::size_t i = 0; i < files.size(); ++i) {
    if (Status s = out.pad_to(m.blobs[i].offset, at); !s) return s.error();
    for (std::uint64_t done = 0; done < files[i].size();) {
      const auto n = static_cast<std::size_t>(std::min<std::uint64_t>(buffer.size(), files[i].size() - done));
      if (Status s = files[i].read_at(done, std::span(buffer.data(), n)); !s) return s.error();
      if (Status s = out.write(std::span(buffer.data(), n)); !s) return s.error();
      done += n;
    }
    at += files[i].size();
  }
  if (Status s = out.commit(); !s) return s.error();
  return m;
}

}  // namespace kiosk::update
