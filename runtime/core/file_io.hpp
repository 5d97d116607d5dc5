// Files: read whole, map read-only (zero-copy blobs), and replace atomically (temporary file in
// the same folder, fsync, rename, fsync of the folder) so nothing half-written ever replaces
// good data.
//
// Every reader here is the one door for outside files: it opens without blocking (a FIFO named
// as input never hangs the program), refuses anything but a regular file after fstat (a folder,
// /dev/zero, a socket) and refuses files over the size limit the caller gives, with an error
// "PATH: what is wrong". Reading stops at the limit even when the size the kernel reports is
// wrong (/proc files say 0; a file may grow while read).
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "core/result.hpp"

namespace kiosk {

// Limits callers pass: a text file a person writes (board.toml, map.toml, a scenario, a BVH
// take), and the default for callers that name none (blobs, recordings).
inline constexpr std::size_t kMaxTextFileBytes = std::size_t{64} << 20;
inline constexpr std::size_t kMaxFileBytesDefault = std::size_t{1} << 30;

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

  static Result<MappedFile> open(const std::string& path, std::size_t max_bytes = kMaxFileBytesDefault);

 private:
  const std::byte* data_ = nullptr;
  std::size_t size_ = 0;
  std::string path_;
};

Result<std::vector<std::byte>> read_file_bytes(const std::string& path, std::size_t max_bytes = kMaxFileBytesDefault);
Result<std::string> read_file_text(const std::string& path, std::size_t max_bytes = kMaxFileBytesDefault);

// The same checks as the readers (regular file, not over max_bytes, opened without blocking) for
// a file a library opens itself by name (libosmium, ffmpeg): call it first.
Status check_input_file(const std::string& path, std::size_t max_bytes);

// The outputs of one command, replaced together at its end: stage() writes each one to its
// temporary beside it (fsync), commit() renames them all over their paths. When any stage fails,
// or the object is destroyed uncommitted (the command failed later), no path is touched and the
// temporaries are removed: a failed command leaves every old output as it was.
class StagedOutputs {
 public:
  StagedOutputs() = default;
  StagedOutputs(const StagedOutputs&) = delete;
  StagedOutputs& operator=(const StagedOutputs&) = delete;
  ~StagedOutputs();

  Status stage(const std::string& path, std::span<const std::byte> bytes);
  Status stage(const std::string& path, const std::string& text);
  Status commit();

 private:
  struct Staged {
    std::string path, temporary;
  };
  std::vector<Staged> staged_;
};

// A folder written as a whole (a capture session): the work goes into staging_folder(dir), a
// fresh sibling, and replace_folder() then swaps it with `dir` in one rename
// (renameat2 RENAME_EXCHANGE; a plain rename when `dir` does not exist yet) and removes the old
// contents. A run killed before the swap leaves `dir` as it was; none leaves old and new mixed.
Result<std::string> staging_folder(const std::string& dir);
Status replace_folder(const std::string& staged, const std::string& dir);

// Checks, before any work, that `path` can later be written by write_file_atomic: its folder
// exists, is a folder and is writable, and `path` itself is not a folder. "PATH: why" if not.
Status check_output_path(const std::string& path);

// Writes bytes to `path` through `path.tmp.<pid>` + fsync + rename: readers see the old file
// or the whole new one, never a part.
Status write_file_atomic(const std::string& path, std::span<const std::byte> bytes);
Status write_file_atomic(const std::string& path, const std::string& text);

}  // namespace kiosk
