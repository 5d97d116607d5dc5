#include "firmware/update/durable_fs.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace kiosk::update {
namespace {

Error errno_error(const std::filesystem::path& path, const char* what) {
  return make_error(path.string() + ": " + what + ": " + std::strerror(errno));
}

}  // namespace

Result<DurableWriter> DurableWriter::create(const std::filesystem::path& path) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return errno_error(path, "create");
  return DurableWriter(fd, path);
}

DurableWriter::DurableWriter(DurableWriter&& other) noexcept : fd_(other.fd_), path_(std::move(other.path_)) {
  other.fd_ = -1;
}

DurableWriter::~DurableWriter() {
  if (fd_ >= 0) ::close(fd_);
}

Status DurableWriter::write(std::span<const std::byte> bytes) {
  for (std::size_t done = 0; done < bytes.size();) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return errno_error(path_, "write");
    if (n == 0) return make_error(path_.string() + ": write: no progress");
    done += static_cast<std::size_t>(n);
  }
  written_ += bytes.size();
  // Start writeback of what is complete so far, without waiting for it: the disk works while the
  // next chunks are read and hashed, and finish()'s fsync has little left to wait for.
  if (written_ - flushed_ >= kWritebackBytes) {
    (void)::sync_file_range(fd_, static_cast<off_t>(flushed_), static_cast<off_t>(written_ - flushed_),
                            SYNC_FILE_RANGE_WRITE);
    flushed_ = written_;
  }
  return {};
}

Status DurableWriter::finish() {
  if (::fsync(fd_) != 0) return errno_error(path_, "fsync");
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) return errno_error(path_, "close");
  return {};
}

Status fsync_dir(const std::filesystem::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return errno_error(dir, "open folder");
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  errno = err;
  if (rc != 0) return errno_error(dir, "fsync folder");
  return {};
}

Status rename_durably(const std::filesystem::path& from, const std::filesystem::path& to) {
  if (::rename(from.c_str(), to.c_str()) != 0) return errno_error(to, "rename");
  return fsync_dir(to.parent_path());
}

Status replace_file_text(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path tmp = path.string() + ".tmp";
  auto out = DurableWriter::create(tmp);
  if (!out) return out.error();
  Status s = out->write(std::as_bytes(std::span(text.data(), text.size())));
  if (s) s = out->finish();
  if (s) s = rename_durably(tmp, path);
  if (!s) ::unlink(tmp.c_str());
  return s;
}

Status empty_dir(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return make_error(dir.string() + ": " + ec.message());
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    std::filesystem::remove(entry.path(), ec);
    if (ec) return make_error(entry.path().string() + ": remove: " + ec.message());
  }
  if (ec) return make_error(dir.string() + ": " + ec.message());
  return fsync_dir(dir);
}

}  // namespace kiosk::update
