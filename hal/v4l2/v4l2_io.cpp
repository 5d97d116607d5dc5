#include "hal/v4l2/v4l2_io.hpp"

#include <fcntl.h>
#include <sys/ioctl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cerrno>

namespace kiosk::hal::v4l2 {

int SystemV4l2Io::open(const char* path, int flags) {
  int fd;
  do fd = ::open(path, flags | O_CLOEXEC);
  while (fd < 0 && errno == EINTR);
  return fd;
}

int SystemV4l2Io::close(int fd) { return ::close(fd); }

int SystemV4l2Io::ioctl(int fd, unsigned long request, void* arg) {
  int rc;
  do rc = ::ioctl(fd, request, arg);
  while (rc < 0 && errno == EINTR);
  return rc;
}

void* SystemV4l2Io::mmap(std::size_t length, int fd, off_t offset) {
  return ::mmap(nullptr, length, PROT_READ | PROT_WRITE, MAP_SHARED, fd, offset);
}

int SystemV4l2Io::munmap(void* address, std::size_t length) { return ::munmap(address, length); }

int SystemV4l2Io::poll(pollfd* fds, nfds_t count, int timeout_ms) {
  // EINTR is returned, not retried: the caller recomputes what is left of its deadline.
  return ::poll(fds, count, timeout_ms);
}

}  // namespace kiosk::hal::v4l2
