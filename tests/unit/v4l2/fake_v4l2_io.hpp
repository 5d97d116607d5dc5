// FakeV4l2Io: an in-memory V4L2 capture node behind hal/v4l2's syscall seam, following the
// V4L2 API's rules for the calls hal/v4l2 makes (QUERYCAP, ENUM_FMT, S_FMT adjusting to what
// the "driver" supports, S_PARM, REQBUFS/QUERYBUF/mmap/QBUF/DQBUF, STREAMON/OFF, poll). Frames
// are delivered by the test into the oldest queued buffer, as a driver fills them; faults are
// injected: an ioctl failing once, a spurious wake-up (DQBUF EAGAIN), an unplug (ENODEV on
// every call, POLLERR|POLLHUP, open ENOENT) and a replug. Also used by tests/bench/v4l2.
#pragma once

#include <linux/videodev2.h>

#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "hal/v4l2/v4l2_io.hpp"

namespace kiosk::test {

struct FakeV4l2Device {
  std::string path = "/dev/video2";
  std::string driver = "uvcvideo";
  std::string card = "Intel(R) RealSense(TM) Depth Ca";
  std::uint32_t device_caps = V4L2_CAP_VIDEO_CAPTURE | V4L2_CAP_STREAMING;
  std::vector<std::uint32_t> formats = {V4L2_PIX_FMT_Z16, V4L2_PIX_FMT_YUYV};
  std::vector<std::pair<std::uint32_t, std::uint32_t>> sizes = {{640, 480}, {848, 480}, {1280, 720}};
  std::uint32_t row_padding_bytes = 0;  // bytesperline = 2 * width + this
  std::uint32_t max_buffers = 8;
  bool has_s_parm = true;
};

class FakeV4l2Io final : public hal::v4l2::V4l2Io {
 public:
  explicit FakeV4l2Io(FakeV4l2Device device = {});

  int open(const char* path, int flags) override;
  int close(int fd) override;
  int ioctl(int fd, unsigned long request, void* arg) override;
  void* mmap(std::size_t length, int fd, off_t offset) override;
  int munmap(void* address, std::size_t length) override;
  int poll(pollfd* fds, nfds_t count, int timeout_ms) override;

  // The driver fills the oldest queued buffer with `counts` (row by row, little-endian,
  // `bytesused` bytes claimed: 0 means the whole image) and marks it done. False when no
  // buffer is queued (a real driver drops the frame; the sequence still advances).
  bool deliver(std::span<const std::uint16_t> counts, std::int64_t timestamp_ns, std::uint32_t bytesused = 0,
               bool error_flag = false);
  void skip_sequence(std::uint32_t frames) { sequence_ += frames; }
  void fail_next(unsigned long request, int err) { failures_[request] = err; }
  void fail_next_mmap(int err) { mmap_failure_ = err; }
  void spurious_wakeup() { spurious_ = true; }
  void unplug() { plugged_ = false; }
  void replug() { plugged_ = true; }

  bool streaming() const { return streaming_; }
  int open_fds() const { return open_fds_; }
  std::size_t mapped() const { return mapped_; }
  std::size_t queued() const { return queued_.size(); }
  int last_poll_timeout_ms = -1;  // what the last poll() was allowed
  int polls = 0;
  std::string last_open_path;
  std::uint32_t bytes_per_line() const { return bytes_per_line_; }

 private:
  struct Done {
    std::uint32_t index, sequence, bytesused, flags;
    std::int64_t timestamp_ns;
  };
  int format_ioctl(unsigned long request, void* arg);
  int buffer_ioctl(unsigned long request, void* arg);
  void describe(std::uint32_t index, v4l2_buffer& b) const;

  FakeV4l2Device device_;
  bool plugged_ = true;
  bool streaming_ = false;
  bool spurious_ = false;
  int open_fds_ = 0;
  int next_fd_ = 40;
  std::uint32_t width_ = 0, height_ = 0, pixel_format_ = 0, bytes_per_line_ = 0;
  std::vector<std::vector<std::uint8_t>> buffers_;
  std::size_t mapped_ = 0;
  // Vectors reserved at REQBUFS, so that streaming allocates nothing here either (the
  // no-allocation test counts every operator new in the process).
  std::vector<std::uint32_t> queued_;
  std::vector<Done> done_;
  std::uint32_t sequence_ = 0;
  std::map<unsigned long, int> failures_;
  int mmap_failure_ = 0;
};

}  // namespace kiosk::test
