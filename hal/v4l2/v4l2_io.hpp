// V4l2Io: the few system calls a V4L2 capture makes, behind one small interface, so that the
// capture code is tested against an in-memory fake (mmap streaming cannot be emulated by
// umockdev) and runs unchanged on the kernel. Each call behaves as the syscall: -1 (or
// MAP_FAILED) with errno set on failure. SystemV4l2Io makes the real calls, retrying EINTR.
#pragma once

#include <poll.h>
#include <sys/types.h>

#include <cstddef>

namespace kiosk::hal::v4l2 {

class V4l2Io {
 public:
  virtual ~V4l2Io() = default;
  virtual int open(const char* path, int flags) = 0;
  virtual int close(int fd) = 0;
  virtual int ioctl(int fd, unsigned long request, void* arg) = 0;
  virtual void* mmap(std::size_t length, int fd, off_t offset) = 0;  // PROT_READ|WRITE, MAP_SHARED
  virtual int munmap(void* address, std::size_t length) = 0;
  virtual int poll(pollfd* fds, nfds_t count, int timeout_ms) = 0;
};

class SystemV4l2Io final : public V4l2Io {
 public:
  int open(const char* path, int flags) override;
  int close(int fd) override;
  int ioctl(int fd, unsigned long request, void* arg) override;
  void* mmap(std::size_t length, int fd, off_t offset) override;
  int munmap(void* address, std::size_t length) override;
  int poll(pollfd* fds, nfds_t count, int timeout_ms) override;
};

}  // namespace kiosk::hal::v4l2
