// Building a blob (tools only): add sections, then finish() lays out the header, the table, the
// 64-byte aligned sections and every hash. write_file() replaces the file atomically.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "blob/format.hpp"
#include "core/result.hpp"

namespace kiosk::blob {

class BlobWriter {
 public:
  explicit BlobWriter(std::uint32_t kind) : kind_(kind) {}

  void set_content_version(std::uint64_t version) { content_version_ = version; }
  void set_build_id(std::span<const std::uint8_t, 16> id);
  // Only for tests of the reader's version checks.
  void set_format_version(std::uint16_t major, std::uint16_t minor);

  // Adds a section of raw bytes. A tag already added is an error when finishing.
  void add_section(std::uint32_t tag, std::span<const std::byte> bytes, std::uint64_t element_count);

  // Adds an array of plain-old-data records; element_count = records.size().
  template <class T>
  void add_array(std::uint32_t tag, std::span<const T> records) {
    add_section(tag, std::as_bytes(records), records.size());
  }
  template <class T>
  void add_array(std::uint32_t tag, const std::vector<T>& records) {
    add_array(tag, std::span<const T>(records));
  }

  Result<std::vector<std::byte>> finish() const;
  Status write_file(const std::string& path) const;

 private:
  struct Pending {
    std::uint32_t tag;
    std::vector<std::byte> bytes;
    std::uint64_t element_count;
  };

  std::uint32_t kind_;
  std::uint16_t major_ = kFormatMajor;
  std::uint16_t minor_ = kFormatMinor;
  std::uint64_t content_version_ = 0;
  std::uint8_t build_id_[16] = {};
  std::vector<Pending> sections_;
};

}  // namespace kiosk::blob
