// The few file operations the installer needs, each durable before it returns: a file written
// and fsynced, a folder fsynced after a rename in it, text replaced by temp + fsync + rename +
// folder fsync. Every error names the path and the errno text (ENOSPC, EIO, ...).
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

#include "core/result.hpp"

namespace kiosk::update {

// A file being written: created (truncated), written in chunks (writeback started every 8 MiB,
// so the disk works while the next chunks are hashed), then fsynced and closed.
class DurableWriter {
 public:
  static Result<DurableWriter> create(const std::filesystem::path& path);
  DurableWriter(DurableWriter&& other) noexcept;
  DurableWriter& operator=(DurableWriter&&) = delete;
  ~DurableWriter();

  Status write(std::span<const std::byte> bytes);
  // fsync + close; the file is complete on disk when this succeeds.
  Status finish();

 private:
  DurableWriter(int fd, std::filesystem::path path) : fd_(fd), path_(std::move(path)) {}
  static constexpr std::uint64_t kWritebackBytes = 8u << 20;
  int fd_ = -1;
  std::filesystem::path path_;
  std::uint64_t written_ = 0, flushed_ = 0;
};

Status fsync_dir(const std::filesystem::path& dir);
Status rename_durably(const std::filesystem::path& from, const std::filesystem::path& to);
// temp + fsync + rename + fsync of the folder: readers see the old text or the new, never a part.
Status replace_file_text(const std::filesystem::path& path, const std::string& text);
// Creates `dir` when missing and removes everything in it (not recursive beyond plain files and
// empty folders: a slot holds plain files only), then fsyncs it.
Status empty_dir(const std::filesystem::path& dir);

}  // namespace kiosk::update
