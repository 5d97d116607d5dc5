#include "core/file_io.hpp"

#include <fcntl.h>
#include <stdio.h>  // renameat2, RENAME_EXCHANGE (glibc 2.28+)
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <utility>

namespace kiosk {
namespace {

std::string errno_text() { return std::strerror(errno); }

Error file_error(const std::string& path, const std::string& what) { return make_error(path + ": " + what); }

bool write_all(int fd, const std::byte* data, std::size_t size) {
  while (size > 0) {
    ssize_t n = ::write(fd, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

// fsync of the folder makes the rename itself durable across a power cut.
void sync_parent_dir(const std::string& path) {
  std::string dir = std::filesystem::path(path).parent_path().string();
  int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
}

std::string parent_folder(const std::string& path) {
  std::string dir = std::filesystem::path(path).parent_path().string();
  return dir.empty() ? "." : dir;
}

std::string temporary_name(const std::string& path) { return path + ".tmp." + std::to_string(::getpid()); }

const char* file_kind(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

class UniqueFd {
 public:
  explicit UniqueFd(int fd) : fd_(fd) {}
  UniqueFd(UniqueFd&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}
  UniqueFd& operator=(UniqueFd&&) = delete;
  ~UniqueFd() {
    if (fd_ >= 0) ::close(fd_);
  }
  int get() const { return fd_; }

 private:
  int fd_;
};

struct OpenedFile {
  UniqueFd fd;
  std::size_t size;
};

std::string over_limit(std::size_t max_bytes) {
  return "larger than the limit of " + std::to_string(max_bytes) + " bytes";
}

// O_NONBLOCK: opening a FIFO for reading returns at once instead of waiting for a writer; the
// fstat after it then refuses the FIFO like every other thing that is not a regular file.
Result<OpenedFile> open_regular_file(const std::string& path, std::size_t max_bytes) {
  UniqueFd fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC));
  if (fd.get() < 0) return file_error(path, "cannot open: " + errno_text());
  struct stat st {};
  if (::fstat(fd.get(), &st) != 0) return file_error(path, "cannot stat: " + errno_text());
  if (!S_ISREG(st.st_mode)) return file_error(path, std::string("not a regular file: it is ") + file_kind(st.st_mode));
  if (st.st_size < 0 || static_cast<std::uintmax_t>(st.st_size) > max_bytes)
    return file_error(path, over_limit(max_bytes));
  return OpenedFile{std::move(fd), static_cast<std::size_t>(st.st_size)};
}

// Reads to the end but never more than max_bytes (+1 to tell "exactly at the limit" from "over").
template <class Buffer>
Result<Buffer> read_regular_file(const std::string& path, std::size_t max_bytes) {
  auto opened = open_regular_file(path, max_bytes);
  if (!opened) return opened.error();
  Buffer buffer;
  buffer.resize(std::min(max_bytes, opened->size) + 1);
  std::size_t used = 0;
  for (;;) {
    if (used == buffer.size()) {
      if (buffer.size() > max_bytes) return file_error(path, over_limit(max_bytes));
      buffer.resize(std::min(max_bytes + 1, buffer.size() * 2));
    }
    ssize_t n = ::read(opened->fd.get(), buffer.data() + used, buffer.size() - used);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return file_error(path, "read error: " + errno_text());
    if (n == 0) break;
    used += static_cast<std::size_t>(n);
  }
  if (used > max_bytes) return file_error(path, over_limit(max_bytes));
  buffer.resize(used);
  return buffer;
}

// Writes and fsyncs `tmp`, the temporary beside `path`; removes it on failure.
Status write_temporary(const std::string& path, const std::string& tmp, std::span<const std::byte> bytes) {
  int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return file_error(tmp, "cannot create: " + errno_text());
  bool written = write_all(fd, bytes.data(), bytes.size()) && ::fsync(fd) == 0;
  std::string why = written ? "" : errno_text();
  if (::close(fd) != 0 && written) {
    written = false;
    why = errno_text();
  }
  if (!written) {
    ::unlink(tmp.c_str());
    return file_error(path, "write failed: " + why);
  }
  return {};
}

}  // namespace

MappedFile::MappedFile(MappedFile&& other) noexcept { *this = std::move(other); }

MappedFile& MappedFile::operator=(MappedFile&& other) noexcept {
  if (this != &other) {
    if (data_ != nullptr) ::munmap(const_cast<std::byte*>(data_), size_);
    data_ = std::exchange(other.data_, nullptr);
    size_ = std::exchange(other.size_, 0);
    path_ = std::move(other.path_);
  }
  return *this;
}

MappedFile::~MappedFile() {
  if (data_ != nullptr) ::munmap(const_cast<std::byte*>(data_), size_);
}

Result<MappedFile> MappedFile::open(const std::string& path, std::size_t max_bytes) {
  auto opened = open_regular_file(path, max_bytes);
  if (!opened) return opened.error();
  MappedFile file;
  file.path_ = path;
  file.size_ = opened->size;
  if (file.size_ > 0) {
    void* p = ::mmap(nullptr, file.size_, PROT_READ, MAP_PRIVATE, opened->fd.get(), 0);
    if (p == MAP_FAILED) return file_error(path, "cannot map: " + errno_text());
    file.data_ = static_cast<const std::byte*>(p);
  }
  return file;
}

Result<std::vector<std::byte>> read_file_bytes(const std::string& path, std::size_t max_bytes) {
  return read_regular_file<std::vector<std::byte>>(path, max_bytes);
}

Result<std::string> read_file_text(const std::string& path, std::size_t max_bytes) {
  return read_regular_file<std::string>(path, max_bytes);
}

Result<std::string> staging_folder(const std::string& dir) {
  std::string trimmed = dir;
  while (trimmed.size() > 1 && trimmed.back() == '/') trimmed.pop_back();
  const std::string staged = trimmed + ".new." + std::to_string(::getpid());
  std::error_code ec;
  std::filesystem::remove_all(staged, ec);  // a leftover of a killed run with this pid
  if (ec) return file_error(staged, "cannot clear: " + ec.message());
  if (!std::filesystem::create_directories(staged, ec) || ec)
    return file_error(staged, "cannot create: " + (ec ? ec.message() : std::string("exists")));
  return staged;
}

Status replace_folder(const std::string& staged, const std::string& dir) {
  struct stat st {};
  if (::stat(dir.c_str(), &st) != 0) {
    if (::rename(staged.c_str(), dir.c_str()) != 0) return file_error(dir, "cannot create: " + errno_text());
    sync_parent_dir(dir);
    return {};
  }
  if (!S_ISDIR(st.st_mode)) return file_error(dir, std::string("cannot be replaced: it is ") + file_kind(st.st_mode));
  if (::renameat2(AT_FDCWD, staged.c_str(), AT_FDCWD, dir.c_str(), RENAME_EXCHANGE) != 0)
    return file_error(dir, "cannot swap in " + staged + ": " + errno_text());
  sync_parent_dir(dir);
  std::error_code ec;
  std::filesystem::remove_all(staged, ec);  // now the old contents
  return {};
}

Status check_input_file(const std::string& path, std::size_t max_bytes) {
  auto opened = open_regular_file(path, max_bytes);
  if (!opened) return opened.error();
  return {};
}

Status check_output_path(const std::string& path) {
  if (path.empty()) return make_error("empty output path");
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode))
    return file_error(path, std::string("cannot be replaced: it is ") + file_kind(st.st_mode));
  const std::string dir = parent_folder(path);
  if (::stat(dir.c_str(), &st) != 0) return file_error(path, "folder " + dir + ": " + errno_text());
  if (!S_ISDIR(st.st_mode)) return file_error(path, dir + " is not a folder");
  // access() says yes to root even on a folder nobody can write to (/proc): try for real.
  const std::string probe = temporary_name(path) + ".probe";
  int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0) return file_error(path, "folder " + dir + " is not writable: " + errno_text());
  ::close(fd);
  ::unlink(probe.c_str());
  return {};
}

Status write_file_atomic(const std::string& path, std::span<const std::byte> bytes) {
  std::string tmp = temporary_name(path);
  if (Status s = write_temporary(path, tmp, bytes); !s) return s;
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    std::string why = errno_text();
    ::unlink(tmp.c_str());
    return file_error(path, "cannot replace: " + why);
  }
  sync_parent_dir(path);
  return {};
}

StagedOutputs::~StagedOutputs() {
  for (const Staged& s : staged_) ::unlink(s.temporary.c_str());
}

Status StagedOutputs::stage(const std::string& path, std::span<const std::byte> bytes) {
  Staged s{path, temporary_name(path) + "." + std::to_string(staged_.size())};
  if (Status w = write_temporary(path, s.temporary, bytes); !w) return w;
  staged_.push_back(std::move(s));
  return {};
}

Status StagedOutputs::stage(const std::string& path, const std::string& text) {
  return stage(path, std::as_bytes(std::span(text.data(), text.size())));
}

Status StagedOutputs::commit() {
  std::vector<Staged> staged = std::move(staged_);
  staged_.clear();
  for (std::size_t i = 0; i < staged.size(); ++i) {
    if (::rename(staged[i].temporary.c_str(), staged[i].path.c_str()) != 0) {
      std::string why = errno_text();
      for (std::size_t k = i; k < staged.size(); ++k) ::unlink(staged[k].temporary.c_str());
      return file_error(staged[i].path, "cannot replace: " + why);
    }
    sync_parent_dir(staged[i].path);
  }
  return {};
}

Status write_file_atomic(const std::string& path, const std::string& text) {
  return write_file_atomic(path, std::as_bytes(std::span(text.data(), text.size())));
}

}  // namespace kiosk
