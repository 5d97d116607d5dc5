// Damaging blobs the way a buggy compiler would write them: change a field or a record, then
// re-seal every section hash and the header hash, so that only the checks past the hashes
// (the runtime's own validation) can tell. Blobs are made at test time from the default
// content (build/data), never committed.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "blob/format.hpp"

namespace kiosk::bad_input {

class DamagedBlob {
 public:
  explicit DamagedBlob(std::vector<std::byte> bytes) : bytes_(std::move(bytes)) {}
  static DamagedBlob read(const std::string& path);

  blob::BlobHeader& header() { return *reinterpret_cast<blob::BlobHeader*>(bytes_.data()); }
  blob::SectionEntry& entry(std::uint32_t tag);
  std::span<std::byte> section(std::uint32_t tag);
  template <class T>
  std::span<T> records(std::uint32_t tag) {
    auto s = section(tag);
    return {reinterpret_cast<T*>(s.data()), s.size() / sizeof(T)};
  }
  std::vector<std::byte>& bytes() { return bytes_; }

  // Every section hash and the header hash made right again for the bytes as they are now.
  DamagedBlob& reseal();
  // The first byte after the table that no section covers (padding), or 0 when there is none.
  std::size_t first_padding_byte();
  void write(const std::string& path) const;

 private:
  std::vector<std::byte> bytes_;
};

}  // namespace kiosk::bad_input
