#include "damage.hpp"

#include <algorithm>
#include <stdexcept>

#include "blob/hash.hpp"
#include "core/file_io.hpp"

namespace kiosk::bad_input {
namespace {

std::span<blob::SectionEntry> table(std::vector<std::byte>& bytes) {
  auto* h = reinterpret_cast<blob::BlobHeader*>(bytes.data());
  return {reinterpret_cast<blob::SectionEntry*>(bytes.data() + sizeof(blob::BlobHeader)), h->section_count};
}

}  // namespace

DamagedBlob DamagedBlob::read(const std::string& path) {
  auto bytes = read_file_bytes(path);
  if (!bytes) throw std::runtime_error(bytes.error().message);
  return DamagedBlob(std::move(*bytes));
}

blob::SectionEntry& DamagedBlob::entry(std::uint32_t tag) {
  for (blob::SectionEntry& e : table(bytes_))
    if (e.tag == tag) return e;
  throw std::runtime_error("no section " + blob::fourcc_text(tag));
}

std::span<std::byte> DamagedBlob::section(std::uint32_t tag) {
  const blob::SectionEntry& e = entry(tag);
  return std::span(bytes_).subspan(e.offset, e.size);
}

DamagedBlob& DamagedBlob::reseal() {
  for (blob::SectionEntry& e : table(bytes_)) e.hash = blob::hash_bytes(std::span(bytes_).subspan(e.offset, e.size));
  const std::size_t table_end = sizeof(blob::BlobHeader) + table(bytes_).size() * sizeof(blob::SectionEntry);
  header().header_hash = blob::hash_header_and_table(std::span(bytes_).first(table_end));
  return *this;
}

std::size_t DamagedBlob::first_padding_byte() {
  std::vector<std::pair<std::uint64_t, std::uint64_t>> covered;
  for (const blob::SectionEntry& e : table(bytes_)) covered.emplace_back(e.offset, e.offset + e.size);
  std::sort(covered.begin(), covered.end());
  std::uint64_t at = sizeof(blob::BlobHeader) + table(bytes_).size() * sizeof(blob::SectionEntry);
  for (const auto& [begin, end] : covered) {
    if (begin > at) return at;
    at = std::max(at, end);
  }
  return at < bytes_.size() ? at : 0;
}

void DamagedBlob::write(const std::string& path) const {
  if (Status s = write_file_atomic(path, std::span<const std::byte>(bytes_)); !s)
    throw std::runtime_error(s.error().message);
}

}  // namespace kiosk::bad_input
