#include "blob/writer.hpp"

#include <cstring>

#include "blob/hash.hpp"
#include "core/file_io.hpp"

namespace kiosk::blob {
namespace {

std::uint64_t align_up(std::uint64_t value) { return (value + kAlignment - 1) / kAlignment * kAlignment; }

}  // namespace

void BlobWriter::set_build_id(std::span<const std::uint8_t, 16> id) { std::memcpy(build_id_, id.data(), 16); }

void BlobWriter::set_format_version(std::uint16_t major, std::uint16_t minor) {
  major_ = major;
  minor_ = minor;
}

void BlobWriter::add_section(std::uint32_t tag, std::span<const std::byte> bytes, std::uint64_t element_count) {
  sections_.push_back({tag, std::vector<std::byte>(bytes.begin(), bytes.end()), element_count});
}

Result<std::vector<std::byte>> BlobWriter::finish() const {
  if (sections_.size() > kMaxSections) return make_error("blob writer: too many sections");
  for (std::size_t i = 0; i < sections_.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (sections_[i].tag == sections_[j].tag)
        return make_error("blob writer: section " + fourcc_text(sections_[i].tag) + " added twice");

  std::uint64_t table_end = sizeof(BlobHeader) + sections_.size() * sizeof(SectionEntry);
  std::vector<SectionEntry> table(sections_.size());
  std::uint64_t offset = align_up(table_end);
  for (std::size_t i = 0; i < sections_.size(); ++i) {
    const Pending& s = sections_[i];
    table[i] = SectionEntry{s.tag, 0, offset, s.bytes.size(), s.element_count, hash_bytes(s.bytes), 0};
    offset = align_up(offset + s.bytes.size());
  }

  std::vector<std::byte> out(offset, std::byte{0});
  BlobHeader header{};
  std::memcpy(header.magic, kMagic, sizeof kMagic);
  header.kind = kind_;
  header.format_major = major_;
  header.format_minor = minor_;
  header.content_version = content_version_;
  std::memcpy(header.build_id, build_id_, 16);
  header.total_size = out.size();
  header.section_count = static_cast<std::uint32_t>(sections_.size());
  std::memcpy(out.data(), &header, sizeof header);
  if (!table.empty()) std::memcpy(out.data() + sizeof header, table.data(), table.size() * sizeof(SectionEntry));
  for (std::size_t i = 0; i < sections_.size(); ++i)
    if (!sections_[i].bytes.empty())
      std::memcpy(out.data() + table[i].offset, sections_[i].bytes.data(), sections_[i].bytes.size());

  header.header_hash = hash_header_and_table(std::span(out).first(table_end));
  std::memcpy(out.data(), &header, sizeof header);
  return out;
}

Status BlobWriter::write_file(const std::string& path) const {
  auto bytes = finish();
  if (!bytes) return make_error(path + ": " + bytes.error().message);
  return write_file_atomic(path, std::span<const std::byte>(*bytes));
}

}  // namespace kiosk::blob
