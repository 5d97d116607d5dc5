// Reading a blob in place: inspect() parses and checks everything without trusting a byte;
// BlobView::open() accepts only a blob that passes every check, then hands out typed spans into
// the caller's memory (a MappedFile, usually) with no copies and no allocation after open().
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "blob/format.hpp"
#include "core/resident_window.hpp"
#include "core/result.hpp"

namespace kiosk::blob {

struct SectionReport {
  SectionEntry entry{};
  bool in_bounds = false;  // offset aligned, inside the blob, not overlapping another section
  bool hash_ok = false;
};

// Everything blobtool shows. `problems` lists each failed check as "<name>: <what>", and is
// empty exactly when the blob is intact.
struct BlobReport {
  bool header_ok = false;  // header and section table could be read
  BlobHeader header{};
  std::vector<SectionReport> sections;
  std::vector<std::string> problems;
};

// Never fails: every problem found is in the report. `name` (usually the file path) prefixes
// each problem. With a `window`, the section hashes report what they read to it (the installer's
// bounded residency); the checks are the same.
BlobReport inspect(std::span<const std::byte> bytes, const std::string& name, ResidentWindow* window = nullptr);

class BlobView {
 public:
  BlobView() = default;

  // Validates size, magic, versions, header hash, table bounds, alignment, overlaps and every
  // section hash. expected_kind 0 accepts any kind. `window`: see inspect().
  static Result<BlobView> open(std::span<const std::byte> bytes, const std::string& name,
                               std::uint32_t expected_kind = 0, ResidentWindow* window = nullptr);

  const BlobHeader& header() const { return *header_; }
  const std::string& name() const { return name_; }
  std::span<const SectionEntry> sections() const { return table_; }

  // The section's bytes, or nullopt when the blob has no such section.
  std::optional<std::span<const std::byte>> section(std::uint32_t tag) const;

  // The section as an array of T: size a multiple of sizeof(T), element_count matching, and
  // alignment checked. The error names the blob and section.
  template <class T>
  Result<std::span<const T>> array(std::uint32_t tag) const;

  // Same as array(), but a missing section is an error too.
  template <class T>
  Result<std::span<const T>> required_array(std::uint32_t tag) const;

  // "<name>: section <TAG>: <what>", for owners that find bad indices inside a section.
  Error section_error(std::uint32_t tag, const std::string& what) const;

 private:
  Result<std::span<const std::byte>> checked_records(std::uint32_t tag, std::size_t record_size,
                                                     std::size_t record_align) const;

  std::span<const std::byte> bytes_;
  const BlobHeader* header_ = nullptr;
  std::span<const SectionEntry> table_;
  std::string name_;
};

template <class T>
Result<std::span<const T>> BlobView::array(std::uint32_t tag) const {
  if (!section(tag)) return std::span<const T>{};
  return required_array<T>(tag);
}

template <class T>
Result<std::span<const T>> BlobView::required_array(std::uint32_t tag) const {
  auto raw = checked_records(tag, sizeof(T), alignof(T));
  if (!raw) return raw.error();
  return std::span<const T>(reinterpret_cast<const T*>(raw->data()), raw->size() / sizeof(T));
}

}  // namespace kiosk::blob
