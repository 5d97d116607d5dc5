// Files: read whole, map read-only (zero-copy blobs), and replace atomically (temporary file in
// the same folder, fsync, rename, fsync of the folder) so nothing half-written ever replaces
// good data.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "core/result.hpp"

namespace kiosk {

// A read-only memory mapping of a whole file; unmapped on destruction. Move-only.
class MappedFile {
 public:
  MappedFile() = default;
  MappedFile(MappedFile&& other) noexcept;
  MappedFile& operator=(MappedFile&& other) noexcept;
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;
  ~MappedFile();

  std::span<const std::byte> bytes() const { return {data_, size_}; }
  const std::string& path() const { return path_; }

  static Result<MappedFile> open(const std::string& path);

 private:
  const std::byte* data_ = nullptr;
  std::size_t size_ = 0;
  std::string path_;
};

Result<std::vector<std::byte>> read_file_bytes(const std::string& path);
Result<std::string> read_file_text(const std::string& path);

// Writes bytes to `path` through `path.tmp.<pid>` + fsync + rename: readers see the old file
// or the whole new one, never a part.
Status write_file_atomic(const std::string& path, std::span<const std::byte> bytes);
Status write_file_atomic(const std::string& path, const std::string& text);

}  // namespace kiosk
