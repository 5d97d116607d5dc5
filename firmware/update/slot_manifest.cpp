#include "firmware/update/slot_manifest.hpp"

#include <sodium.h>

#include <charconv>
#include <sstream>

#include "core/file_io.hpp"
#include "update/byte_source.hpp"
#include "update/manifest.hpp"

namespace kiosk::update {
namespace {

bool parse_hash(const std::string& text, Hash& out) {
  if (text.size() != 2 * out.size()) return false;
  for (std::size_t i = 0; i < out.size(); ++i) {
    unsigned v = 0;
    auto [p, ec] = std::from_chars(text.data() + 2 * i, text.data() + 2 * i + 2, v, 16);
    if (ec != std::errc{} || p != text.data() + 2 * i + 2) return false;
    out[i] = static_cast<std::uint8_t>(v);
  }
  return true;
}

Result<Hash> hash_file(const std::filesystem::path& path) {
  auto file = FileSource::open(path.string());
  if (!file) return file.error();
  std::vector<std::byte> buffer(1 << 20);
  crypto_generichash_state state;
  crypto_generichash_init(&state, nullptr, 0, kHashBytes);
  for (std::uint64_t done = 0; done < file->size();) {
    const auto n = static_cast<std::size_t>(std::min<std::uint64_t>(buffer.size(), file->size() - done));
    if (Status s = file->read_at(done, std::span(buffer.data(), n)); !s) return s.error();
    crypto_generichash_update(&state, reinterpret_cast<const unsigned char*>(buffer.data()), n);
    done += n;
  }
  Hash h{};
  crypto_generichash_final(&state, h.data(), h.size());
  return h;
}

}  // namespace

std::string format_slot_manifest(const SlotManifest& m) {
  std::ostringstream o;
  o << "kiosk-slot 1\ncontent-version " << m.content_version << "\n";
  for (const SlotFile& f : m.files)
    o << "file " << f.name << " " << f.size << " " << hex(f.hash.data(), f.hash.size()) << "\n";
  return o.str();
}

Result<SlotManifest> read_slot_manifest(const std::filesystem::path& slot_dir) {
  const std::string name = (slot_dir / kSlotManifestName).string();
  auto text = read_file_text(name);
  if (!text) return text.error();
  std::istringstream in(*text);
  std::string word, line;
  SlotManifest m;
  if (!std::getline(in, line) || line != "kiosk-slot 1") return make_error(name + ": not a slot manifest");
  if (!(in >> word >> m.content_version) || word != "content-version") return make_error(name + ": no content version");
  while (in >> word) {
    SlotFile f;
    std::string hash;
    if (word != "file" || !(in >> f.name >> f.size >> hash) || !parse_hash(hash, f.hash) ||
        f.name.find('/') != std::string::npos || f.name.empty() || f.name[0] == '.')
      return make_error(name + ": bad file line");
    m.files.push_back(f);
  }
  if (m.files.empty()) return make_error(name + ": lists no files");
  return m;
}

Result<SlotManifest> verify_slot(const std::filesystem::path& slot_dir) {
  auto m = read_slot_manifest(slot_dir);
  if (!m) return m.error();
  for (const SlotFile& f : m->files) {
    const auto path = slot_dir / f.name;
    std::error_code ec;
    const auto size = std::filesystem::file_size(path, ec);
    if (ec) return make_error(path.string() + ": " + ec.message());
    if (size != f.size)
      return make_error(path.string() + ": " + std::to_string(size) + " bytes, the slot manifest says " +
                        std::to_string(f.size));
    auto h = hash_file(path);
    if (!h) return h.error();
    if (*h != f.hash) return make_error(path.string() + ": hash differs from the slot manifest");
  }
  return m;
}

}  // namespace kiosk::update
