#include "blob/reader.hpp"

#include <algorithm>
#include <cstring>

#include "blob/hash.hpp"

namespace kiosk::blob {
namespace {

constexpr std::uint64_t kHeaderSize = sizeof(BlobHeader);
constexpr std::uint64_t kEntrySize = sizeof(SectionEntry);

std::string section_prefix(const std::string& name, std::uint32_t tag) {
  return name + ": section " + fourcc_text(tag) + ": ";
}

// Checks the fixed header; returns false when nothing after it can be trusted.
bool check_header(std::span<const std::byte> bytes, const std::string& name, BlobReport& report) {
  auto fail = [&](const std::string& what) {
    report.problems.push_back(name + ": header: " + what);
    return false;
  };
  if (bytes.size() < kHeaderSize)
    return fail("truncated: " + std::to_string(bytes.size()) + " bytes, a header needs 64");
  std::memcpy(&report.header, bytes.data(), kHeaderSize);
  const BlobHeader& h = report.header;
  if (std::memcmp(h.magic, kMagic, sizeof kMagic) != 0) return fail("bad magic (not a kiosk blob)");
  if (h.format_major > kFormatMajor)
    return fail("format version " + std::to_string(h.format_major) + "." + std::to_string(h.format_minor) +
                " is newer than this reader (" + std::to_string(kFormatMajor) + ".x): update the firmware");
  if (h.format_major == 0) return fail("format major version 0 is not a released format");
  if (h.total_size != bytes.size())
    return fail((h.total_size > bytes.size() ? "truncated: header says " : "size mismatch: header says ") +
                std::to_string(h.total_size) + " bytes, file has " + std::to_string(bytes.size()));
  if (h.section_count > kMaxSections)
    return fail("section count " + std::to_string(h.section_count) + " exceeds " + std::to_string(kMaxSections));
  std::uint64_t table_end = kHeaderSize + std::uint64_t(h.section_count) * kEntrySize;
  if (table_end > bytes.size()) return fail("section table out of bounds");
  if (hash_header_and_table(bytes.first(table_end)) != h.header_hash) return fail("header hash mismatch");
  if (h.reserved != 0) return fail("reserved field is " + std::to_string(h.reserved) + ", not zero");
  return true;
}

void check_section_bounds(std::uint64_t table_end, std::uint64_t blob_size, const std::string& name, SectionReport& s,
                          std::vector<std::string>& problems) {
  const SectionEntry& e = s.entry;
  std::string where = section_prefix(name, e.tag);
  if (e.reserved != 0 || e.reserved2 != 0) problems.push_back(where + "reserved fields are not zero");
  if (e.offset % kAlignment != 0) {
    problems.push_back(where + "offset " + std::to_string(e.offset) + " is not 64-byte aligned");
  } else if (e.offset < table_end || e.offset > blob_size || e.size > blob_size - e.offset) {
    problems.push_back(where + "out of bounds (offset " + std::to_string(e.offset) + ", size " +
                       std::to_string(e.size) + ", blob " + std::to_string(blob_size) + " bytes)");
  } else {
    s.in_bounds = true;
  }
}

// Sections may not share bytes or tags; marks both sides of an overlap out of bounds.
void check_overlaps_and_tags(const std::string& name, std::vector<SectionReport>& sections,
                             std::vector<std::string>& problems) {
  std::vector<std::size_t> order(sections.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return sections[a].entry.offset < sections[b].entry.offset; });
  for (std::size_t k = 1; k < order.size(); ++k) {
    SectionReport& prev = sections[order[k - 1]];
    SectionReport& cur = sections[order[k]];
    if (prev.in_bounds && cur.in_bounds && prev.entry.offset + prev.entry.size > cur.entry.offset) {
      problems.push_back(section_prefix(name, cur.entry.tag) + "overlaps section " + fourcc_text(prev.entry.tag));
      prev.in_bounds = cur.in_bounds = false;
    }
  }
  for (std::size_t i = 0; i < sections.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (sections[i].entry.tag == sections[j].entry.tag) {
        problems.push_back(section_prefix(name, sections[i].entry.tag) + "appears twice");
        break;
      }
}

// No byte of the blob is outside every check: the bytes between the table and the first
// section, between sections and after the last are padding, which the writer leaves zero and no
// hash covers, so anything else there is damage. Runs after the bounds checks, on in-bounds
// sections only (an out-of-bounds one is a problem already).
void check_padding(std::span<const std::byte> bytes, std::uint64_t table_end, const std::string& name,
                   const std::vector<SectionReport>& sections, std::vector<std::string>& problems) {
  std::vector<std::pair<std::uint64_t, std::uint64_t>> covered;
  for (const SectionReport& s : sections)
    if (s.in_bounds) covered.emplace_back(s.entry.offset, s.entry.offset + s.entry.size);
  if (covered.size() != sections.size()) return;
  std::sort(covered.begin(), covered.end());
  covered.emplace_back(bytes.size(), bytes.size());
  std::uint64_t at = table_end;
  for (const auto& [begin, end] : covered) {
    for (std::uint64_t i = at; i < begin; ++i)
      if (bytes[i] != std::byte{0}) {
        problems.push_back(name + ": padding at byte " + std::to_string(i) + " is not zero");
        return;
      }
    at = std::max(at, end);
  }
}

}  // namespace

BlobReport inspect(std::span<const std::byte> bytes, const std::string& name, ResidentWindow* window) {
  BlobReport report;
  if (!check_header(bytes, name, report)) return report;
  report.header_ok = true;
  std::uint64_t table_end = kHeaderSize + std::uint64_t(report.header.section_count) * kEntrySize;
  report.sections.resize(report.header.section_count);
  for (std::size_t i = 0; i < report.sections.size(); ++i) {
    std::memcpy(&report.sections[i].entry, bytes.data() + kHeaderSize + i * kEntrySize, kEntrySize);
    check_section_bounds(table_end, bytes.size(), name, report.sections[i], report.problems);
  }
  check_overlaps_and_tags(name, report.sections, report.problems);
  check_padding(bytes, table_end, name, report.sections, report.problems);
  for (SectionReport& s : report.sections) {
    if (!s.in_bounds) continue;
    s.hash_ok = hash_bytes(bytes.subspan(s.entry.offset, s.entry.size), window) == s.entry.hash;
    if (!s.hash_ok) report.problems.push_back(section_prefix(name, s.entry.tag) + "hash mismatch");
  }
  return report;
}

Result<BlobView> BlobView::open(std::span<const std::byte> bytes, const std::string& name, std::uint32_t expected_kind,
                                ResidentWindow* window) {
  if (reinterpret_cast<std::uintptr_t>(bytes.data()) % alignof(std::uint64_t) != 0)
    return make_error(name + ": blob is not 8-byte aligned in memory");
  BlobReport report = inspect(bytes, name, window);
  if (!report.problems.empty()) return make_error(report.problems.front());
  if (expected_kind != 0 && report.header.kind != expected_kind)
    return make_error(name + ": header: kind '" + fourcc_text(report.header.kind) + "', expected '" +
                      fourcc_text(expected_kind) + "'");
  BlobView view;
  view.bytes_ = bytes;
  view.header_ = reinterpret_cast<const BlobHeader*>(bytes.data());
  view.table_ = {reinterpret_cast<const SectionEntry*>(bytes.data() + kHeaderSize), report.header.section_count};
  view.name_ = name;
  return view;
}

std::optional<std::span<const std::byte>> BlobView::section(std::uint32_t tag) const {
  for (const SectionEntry& e : table_)
    if (e.tag == tag) return bytes_.subspan(e.offset, e.size);
  return std::nullopt;
}

Error BlobView::section_error(std::uint32_t tag, const std::string& what) const {
  return make_error(section_prefix(name_, tag) + what);
}

Result<std::span<const std::byte>> BlobView::checked_records(std::uint32_t tag, std::size_t record_size,
                                                             std::size_t record_align) const {
  const SectionEntry* entry = nullptr;
  for (const SectionEntry& e : table_)
    if (e.tag == tag) entry = &e;
  if (entry == nullptr) return section_error(tag, "missing");
  if (entry->size % record_size != 0)
    return section_error(tag, "size " + std::to_string(entry->size) + " is not a multiple of the record size " +
                                  std::to_string(record_size));
  if (entry->element_count != entry->size / record_size)
    return section_error(tag, "element count " + std::to_string(entry->element_count) + " does not match " +
                                  std::to_string(entry->size / record_size) + " records");
  auto bytes = bytes_.subspan(entry->offset, entry->size);
  if (reinterpret_cast<std::uintptr_t>(bytes.data()) % record_align != 0)
    return section_error(tag, "misaligned for its record type");
  return bytes;
}

}  // namespace kiosk::blob
