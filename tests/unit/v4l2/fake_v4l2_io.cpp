#include "fake_v4l2_io.hpp"

#include <sys/mman.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <utility>

namespace kiosk::test {
namespace {

void copy_name(__u8* dst, std::size_t size, const std::string& src) {
  std::memset(dst, 0, size);
  std::memcpy(dst, src.data(), std::min(size - 1, src.size()));
}

int fail(int err) {
  errno = err;
  return -1;
}

constexpr std::uint32_t kPage = 4096;

}  // namespace

FakeV4l2Io::FakeV4l2Io(FakeV4l2Device device) : device_(std::move(device)) {}

int FakeV4l2Io::open(const char* path, int) {
  last_open_path = path;
  if (!plugged_ || path != device_.path) return fail(ENOENT);
  ++open_fds_;
  return next_fd_;
}

int FakeV4l2Io::close(int) {
  --open_fds_;
  streaming_ = false;
  return 0;
}

int FakeV4l2Io::ioctl(int, unsigned long request, void* arg) {
  if (!plugged_) return fail(ENODEV);
  if (auto f = failures_.find(request); f != failures_.end()) {
    const int err = f->second;
    failures_.erase(f);
    return fail(err);
  }
  switch (request) {
    case VIDIOC_QUERYCAP: {
      auto* cap = static_cast<v4l2_capability*>(arg);
      *cap = {};
      copy_name(cap->driver, sizeof cap->driver, device_.driver);
      copy_name(cap->card, sizeof cap->card, device_.card);
      copy_name(cap->bus_info, sizeof cap->bus_info, "usb-0000:00:14.0-2");
      cap->device_caps = device_.device_caps;
      cap->capabilities = device_.device_caps | V4L2_CAP_DEVICE_CAPS;
      return 0;
    }
    case VIDIOC_ENUM_FMT:
    case VIDIOC_S_FMT:
    case VIDIOC_S_PARM:
      return format_ioctl(request, arg);
    default:
      return buffer_ioctl(request, arg);
  }
}

int FakeV4l2Io::format_ioctl(unsigned long request, void* arg) {
  if (request == VIDIOC_ENUM_FMT) {
    auto* d = static_cast<v4l2_fmtdesc*>(arg);
    if (d->type != V4L2_BUF_TYPE_VIDEO_CAPTURE || d->index >= device_.formats.size()) return fail(EINVAL);
    d->pixelformat = device_.formats[d->index];
    return 0;
  }
  if (request == VIDIOC_S_PARM) {
    if (!device_.has_s_parm) return fail(ENOTTY);
    auto* p = static_cast<v4l2_streamparm*>(arg);
    p->parm.capture.capability = V4L2_CAP_TIMEPERFRAME;
    return 0;  // every rate asked for is taken
  }
  if (streaming_ || !buffers_.empty()) return fail(EBUSY);
  auto* f = static_cast<v4l2_format*>(arg);
  // As drivers do: an unknown format becomes the first one, a size the nearest one offered.
  if (std::find(device_.formats.begin(), device_.formats.end(), f->fmt.pix.pixelformat) == device_.formats.end())
    f->fmt.pix.pixelformat = device_.formats.front();
  auto nearest = std::min_element(device_.sizes.begin(), device_.sizes.end(), [f](const auto& a, const auto& b) {
    auto d = [f](const auto& s) {
      return std::abs(int(s.first) - int(f->fmt.pix.width)) + std::abs(int(s.second) - int(f->fmt.pix.height));
    };
    return d(a) < d(b);
  });
  f->fmt.pix.width = nearest->first;
  f->fmt.pix.height = nearest->second;
  f->fmt.pix.bytesperline = 2 * f->fmt.pix.width + device_.row_padding_bytes;
  f->fmt.pix.sizeimage = f->fmt.pix.bytesperline * f->fmt.pix.height;
  width_ = f->fmt.pix.width, height_ = f->fmt.pix.height;
  pixel_format_ = f->fmt.pix.pixelformat, bytes_per_line_ = f->fmt.pix.bytesperline;
  return 0;
}

void FakeV4l2Io::describe(std::uint32_t index, v4l2_buffer& b) const {
  b.index = index;
  b.length = static_cast<std::uint32_t>(buffers_[index].size());
  b.m.offset = index * static_cast<std::uint32_t>((buffers_[index].size() + kPage - 1) / kPage * kPage);
}

int FakeV4l2Io::buffer_ioctl(unsigned long request, void* arg) {
  auto* b = static_cast<v4l2_buffer*>(arg);
  switch (request) {
    case VIDIOC_REQBUFS: {
      auto* r = static_cast<v4l2_requestbuffers*>(arg);
      if (r->memory != V4L2_MEMORY_MMAP) return fail(EINVAL);
      if (streaming_ || mapped_ > 0) return fail(EBUSY);
      r->count = std::min(r->count, device_.max_buffers);
      buffers_.assign(r->count, std::vector<std::uint8_t>(bytes_per_line_ * height_));
      queued_.clear(), done_.clear();
      queued_.reserve(r->count), done_.reserve(r->count);
      return 0;
    }
    case VIDIOC_QUERYBUF:
      if (b->index >= buffers_.size()) return fail(EINVAL);
      describe(b->index, *b);
      return 0;
    case VIDIOC_QBUF:
      if (b->index >= buffers_.size()) return fail(EINVAL);
      if (std::find(queued_.begin(), queued_.end(), b->index) != queued_.end()) return fail(EINVAL);
      queued_.push_back(b->index);
      return 0;
    case VIDIOC_DQBUF: {
      if (!streaming_) return fail(EINVAL);
      if (done_.empty()) return fail(EAGAIN);
      const Done d = done_.front();
      done_.erase(done_.begin());
      describe(d.index, *b);
      b->sequence = d.sequence, b->bytesused = d.bytesused;
      b->flags = d.flags | V4L2_BUF_FLAG_TIMESTAMP_MONOTONIC;
      b->timestamp.tv_sec = d.timestamp_ns / 1'000'000'000;
      b->timestamp.tv_usec = (d.timestamp_ns % 1'000'000'000) / 1000;
      return 0;
    }
    case VIDIOC_STREAMON:
      if (buffers_.empty()) return fail(EINVAL);
      streaming_ = true;
      return 0;
    case VIDIOC_STREAMOFF:
      streaming_ = false;
      for (const Done& d : done_) queued_.push_back(d.index);
      done_.clear();
      return 0;
    default:
      return fail(ENOTTY);
  }
}

void* FakeV4l2Io::mmap(std::size_t length, int, off_t offset) {
  if (!plugged_) {
    errno = ENODEV;
    return MAP_FAILED;
  }
  if (mmap_failure_) {
    errno = std::exchange(mmap_failure_, 0);
    return MAP_FAILED;
  }
  for (std::uint32_t i = 0; i < buffers_.size(); ++i) {
    v4l2_buffer b{};
    describe(i, b);
    if (off_t(b.m.offset) == offset && length <= buffers_[i].size()) {
      ++mapped_;
      return buffers_[i].data();
    }
  }
  errno = EINVAL;
  return MAP_FAILED;
}

int FakeV4l2Io::munmap(void*, std::size_t) {
  if (mapped_ > 0) --mapped_;
  if (mapped_ == 0 && !plugged_) buffers_.clear();
  return 0;
}

int FakeV4l2Io::poll(pollfd* fds, nfds_t, int timeout_ms) {
  last_poll_timeout_ms = timeout_ms;
  ++polls;
  fds[0].revents = 0;
  if (!plugged_) fds[0].revents = POLLERR | POLLHUP;
  else if (!done_.empty() || spurious_) fds[0].revents = POLLIN;
  spurious_ = false;
  return fds[0].revents ? 1 : 0;
}

bool FakeV4l2Io::deliver(std::span<const std::uint16_t> counts, std::int64_t timestamp_ns, std::uint32_t bytesused,
                         bool error_flag) {
  const std::uint32_t sequence = sequence_++;
  if (!streaming_ || queued_.empty()) return false;
  const std::uint32_t index = queued_.front();
  queued_.erase(queued_.begin());
  std::vector<std::uint8_t>& mem = buffers_[index];
  // Row by row, little-endian (the host's order on every machine this runs on).
  const std::size_t rows = std::min<std::size_t>(height_, counts.size() / width_);
  for (std::size_t y = 0; y < rows; ++y)
    std::memcpy(mem.data() + y * bytes_per_line_, counts.data() + y * width_, 2 * std::size_t(width_));
  const std::uint32_t used = bytesused ? bytesused : static_cast<std::uint32_t>(mem.size());
  done_.push_back({index, sequence, used, error_flag ? std::uint32_t(V4L2_BUF_FLAG_ERROR) : 0u, timestamp_ns});
  return true;
}

}  // namespace kiosk::test
