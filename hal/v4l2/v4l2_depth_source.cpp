#include "hal/v4l2/v4l2_depth_source.hpp"

#include <fcntl.h>
#include <sys/mman.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace kiosk::hal::v4l2 {
namespace {

constexpr std::int64_t kMsNs = 1'000'000;

std::string c_string(const __u8* bytes, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(bytes), strnlen(reinterpret_cast<const char*>(bytes), size));
}

std::string device_path(const std::string& device) {
  return device.front() == '/' ? device : "/dev/v4l/by-id/" + device;
}

std::int64_t to_ns(const timeval& tv) {
  return std::int64_t(tv.tv_sec) * 1'000'000'000 + std::int64_t(tv.tv_usec) * 1000;
}

Status validate(const V4l2DepthConfig& c) {
  const std::string k = c.config_key + ".";
  if (c.device.empty()) return make_error(k + "device: empty (a path or a /dev/v4l/by-id name)");
  // Single-channel 16-bit little-endian formats only: what the conversion reads.
  if (c.pixel_format != V4L2_PIX_FMT_Z16 && c.pixel_format != V4L2_PIX_FMT_Y16)
    return make_error(k + "format: \"" + fourcc_name(c.pixel_format) +
                      "\" is not a 16-bit depth format (Z16, or Y16 for test devices)");
  if (c.fps < 1 || c.fps > 300) return make_error(k + "fps: " + std::to_string(c.fps) + " is outside 1..300");
  if (c.buffer_count < 2 || c.buffer_count > 32)
    return make_error(k + "buffers: " + std::to_string(c.buffer_count) + " is outside 2..32");
  if (!(c.depth_units_mm > 0.0f) || !(c.depth_units_mm <= 1000.0f))
    return make_error(k + "depth_units_mm: must be > 0 and <= 1000");
  const tracking::DepthIntrinsics& in = c.intrinsics;
  if (in.width_px < 1 || in.height_px < 1 || in.width_px > 16384 || in.height_px > 16384)
    return make_error(k + "width/height: outside 1..16384");
  if (!(in.fx_px > 0) || !(in.fy_px > 0)) return make_error(k + "fx/fy: must be > 0");
  return {};
}

}  // namespace

V4l2DepthSource::V4l2DepthSource(V4l2DepthConfig config, V4l2Io& io)
    : config_(std::move(config)), io_(&io), path_(device_path(config_.device)) {
  layout_.width_px = config_.intrinsics.width_px;
  layout_.height_px = config_.intrinsics.height_px;
  layout_.depth_units_mm = config_.depth_units_mm;
}

V4l2DepthSource::~V4l2DepthSource() { disconnect(); }

Result<std::unique_ptr<V4l2DepthSource>> V4l2DepthSource::open(V4l2DepthConfig config, V4l2Io& io) {
  if (Status ok = validate(config); !ok) return ok.error();
  std::unique_ptr<V4l2DepthSource> source(new V4l2DepthSource(std::move(config), io));
  if (Status ok = source->connect(); !ok) return ok.error();
  return source;
}

Result<std::unique_ptr<V4l2DepthSource>> V4l2DepthSource::open(V4l2DepthConfig config) {
  static SystemV4l2Io kernel;  // stateless: one for every source
  return open(std::move(config), kernel);
}

std::string V4l2DepthSource::where() const {
  std::string s = path_;
  if (!stream_.driver.empty()) s += " (" + stream_.driver + ", " + stream_.card + ")";
  return s;
}

Status V4l2DepthSource::connect() {
  stream_ = {};
  fd_ = io_->open(path_.c_str(), O_RDWR | O_NONBLOCK);
  if (fd_ < 0) {
    const int err = errno;
    return make_error(config_.config_key + ".device: " + path_ + ": " +
                      (err == ENOENT ? "no such device (unplugged?)" : std::strerror(err)));
  }
  Status ok = negotiate();
  if (ok) ok = map_buffers();
  if (ok) {
    int type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    if (io_->ioctl(fd_, VIDIOC_STREAMON, &type) != 0)
      ok = make_error(config_.config_key + ".device: " + where() + ": STREAMON: " + std::strerror(errno));
  }
  if (!ok) {
    disconnect();
    return ok;
  }
  stats_.streaming = true;
  have_sequence_ = false;
  return {};
}

Status V4l2DepthSource::negotiate() {
  const std::string k = config_.config_key + ".";
  v4l2_capability cap{};
  if (io_->ioctl(fd_, VIDIOC_QUERYCAP, &cap) != 0)
    return make_error(k + "device: " + path_ + ": not a V4L2 device (QUERYCAP: " + std::strerror(errno) + ")");
  stream_.driver = c_string(cap.driver, sizeof cap.driver);
  stream_.card = c_string(cap.card, sizeof cap.card);
  stream_.bus_info = c_string(cap.bus_info, sizeof cap.bus_info);
  const std::uint32_t caps = (cap.capabilities & V4L2_CAP_DEVICE_CAPS) ? cap.device_caps : cap.capabilities;
  if (!(caps & V4L2_CAP_VIDEO_CAPTURE) || !(caps & V4L2_CAP_STREAMING))
    return make_error(k + "device: " + where() +
                      ": not a streaming capture node (a metadata node? try the next video index)");

  std::string offered;
  bool found = false;
  for (std::uint32_t i = 0; i < 256; ++i) {
    v4l2_fmtdesc d{};
    d.index = i;
    d.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    if (io_->ioctl(fd_, VIDIOC_ENUM_FMT, &d) != 0) break;
    found |= d.pixelformat == config_.pixel_format;
    offered += (offered.empty() ? "" : ", ") + fourcc_name(d.pixelformat);
  }
  if (!found)
    return make_error(k + "format: " + where() + " offers " + (offered.empty() ? "no formats" : offered) + ", not " +
                      fourcc_name(config_.pixel_format));

  v4l2_format f{};
  f.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  f.fmt.pix.width = static_cast<std::uint32_t>(layout_.width_px);
  f.fmt.pix.height = static_cast<std::uint32_t>(layout_.height_px);
  f.fmt.pix.pixelformat = config_.pixel_format;
  f.fmt.pix.field = V4L2_FIELD_NONE;
  if (io_->ioctl(fd_, VIDIOC_S_FMT, &f) != 0)
    return make_error(k + "format: " + where() + ": S_FMT refused: " + std::strerror(errno));
  if (f.fmt.pix.pixelformat != config_.pixel_format || f.fmt.pix.width != std::uint32_t(layout_.width_px) ||
      f.fmt.pix.height != std::uint32_t(layout_.height_px))
    return make_error(k + "width/height: " + where() + " gives " + std::to_string(f.fmt.pix.width) + "x" +
                      std::to_string(f.fmt.pix.height) + " " + fourcc_name(f.fmt.pix.pixelformat) + ", not " +
                      std::to_string(layout_.width_px) + "x" + std::to_string(layout_.height_px) + " " +
                      fourcc_name(config_.pixel_format));
  // Some drivers leave bytesperline 0 for packed formats.
  stream_.bytes_per_line = f.fmt.pix.bytesperline ? f.fmt.pix.bytesperline : 2 * f.fmt.pix.width;
  stream_.size_image = f.fmt.pix.sizeimage;
  stream_.pixel_format = f.fmt.pix.pixelformat;
  layout_.bytes_per_line = stream_.bytes_per_line;
  if (converter_.layout().bytes_per_line != layout_.bytes_per_line) converter_ = DepthConverter(layout_);
  if (stream_.bytes_per_line < 2 * f.fmt.pix.width)
    return make_error(k + "format: " + where() + ": rows of " + std::to_string(stream_.bytes_per_line) +
                      " bytes cannot hold 16-bit pixels");

  v4l2_streamparm parm{};
  parm.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  parm.parm.capture.timeperframe = {1, static_cast<std::uint32_t>(config_.fps)};
  if (io_->ioctl(fd_, VIDIOC_S_PARM, &parm) == 0 && parm.parm.capture.timeperframe.numerator > 0)
    stream_.fps = double(parm.parm.capture.timeperframe.denominator) / parm.parm.capture.timeperframe.numerator;
  else if (errno != ENOTTY && errno != EINVAL)
    return make_error(k + "fps: " + where() + ": S_PARM: " + std::strerror(errno));
  return {};
}

Status V4l2DepthSource::map_buffers() {
  const std::string k = config_.config_key + ".device: ";
  v4l2_requestbuffers req{};
  req.count = static_cast<std::uint32_t>(config_.buffer_count);
  req.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  req.memory = V4L2_MEMORY_MMAP;
  if (io_->ioctl(fd_, VIDIOC_REQBUFS, &req) != 0)
    return make_error(k + where() + ": REQBUFS (mmap streaming): " + std::strerror(errno));
  if (req.count < 2) return make_error(k + where() + ": the driver gave " + std::to_string(req.count) + " buffers");
  for (std::uint32_t i = 0; i < req.count; ++i) {
    v4l2_buffer b{};
    b.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    b.memory = V4L2_MEMORY_MMAP;
    b.index = i;
    if (io_->ioctl(fd_, VIDIOC_QUERYBUF, &b) != 0)
      return make_error(k + where() + ": QUERYBUF " + std::to_string(i) + ": " + std::strerror(errno));
    void* data = io_->mmap(b.length, fd_, static_cast<off_t>(b.m.offset));
    if (data == MAP_FAILED)
      return make_error(k + where() + ": mmap buffer " + std::to_string(i) + ": " + std::strerror(errno));
    buffers_.push_back({data, b.length});
    if (io_->ioctl(fd_, VIDIOC_QBUF, &b) != 0)
      return make_error(k + where() + ": QBUF " + std::to_string(i) + ": " + std::strerror(errno));
  }
  stream_.buffer_count = static_cast<int>(req.count);
  return {};
}

void V4l2DepthSource::disconnect() {
  if (fd_ >= 0 && stats_.streaming) {
    int type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    io_->ioctl(fd_, VIDIOC_STREAMOFF, &type);
  }
  for (const Buffer& b : buffers_) io_->munmap(b.data, b.length);
  buffers_.clear();
  if (fd_ >= 0) {
    v4l2_requestbuffers req{};
    req.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    req.memory = V4L2_MEMORY_MMAP;
    io_->ioctl(fd_, VIDIOC_REQBUFS, &req);  // count 0: frees the driver's buffers
    io_->close(fd_);
  }
  fd_ = -1;
  stats_.streaming = false;
}

Error V4l2DepthSource::lose(std::int64_t now_ns, const std::string& why) {
  ++stats_.losses;
  stats_.last_error = config_.config_key + ".device: " + where() + ": lost (" + why + "); retrying";
  disconnect();
  next_retry_ns_ = now_ns + config_.retry_interval_ns;
  return make_error(stats_.last_error);
}

bool V4l2DepthSource::take(const v4l2_buffer& b, std::int64_t now_ns, tracking::DepthImage& out) {
  if (have_sequence_ && b.sequence > last_sequence_ + 1) stats_.sequence_gaps += b.sequence - last_sequence_ - 1;
  have_sequence_ = true;
  last_sequence_ = b.sequence;
  if (b.flags & V4L2_BUF_FLAG_ERROR) {
    ++stats_.error_buffers;
    return false;
  }
  const Buffer& mapped = buffers_[b.index];
  const std::size_t used = std::min<std::size_t>(b.bytesused, mapped.length);
  const std::span<const std::uint8_t> bytes(static_cast<const std::uint8_t*>(mapped.data), used);
  if (converter_.convert(bytes, out.depth_mm) != BufferProblem::ok) {
    ++stats_.short_buffers;
    return false;
  }
  const bool monotonic = (b.flags & V4L2_BUF_FLAG_TIMESTAMP_MASK) == V4L2_BUF_FLAG_TIMESTAMP_MONOTONIC;
  out.timestamp_ns = monotonic ? to_ns(b.timestamp) : now_ns;
  out.sequence = b.sequence;
  out.intrinsics = config_.intrinsics;
  ++stats_.frames;
  return true;
}

Result<bool> V4l2DepthSource::dequeue(std::int64_t now_ns, tracking::DepthImage& out) {
  v4l2_buffer b{};
  b.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  b.memory = V4L2_MEMORY_MMAP;
  if (io_->ioctl(fd_, VIDIOC_DQBUF, &b) != 0) {
    const int err = errno;
    if (err == EAGAIN) return false;
    return lose(now_ns, std::string("DQBUF: ") + std::strerror(err));
  }
  if (b.index >= buffers_.size()) return lose(now_ns, "DQBUF gave buffer " + std::to_string(b.index));
  const bool got = take(b, now_ns, out);
  if (io_->ioctl(fd_, VIDIOC_QBUF, &b) != 0) return lose(now_ns, std::string("QBUF: ") + std::strerror(errno));
  return got;
}

Result<bool> V4l2DepthSource::read_frame(std::int64_t now_ns, std::int64_t deadline_ns, tracking::DepthImage& out) {
  if (out.depth_mm.size() != static_cast<std::size_t>(layout_.width_px) * static_cast<std::size_t>(layout_.height_px))
    return make_error(config_.config_key + ": read_frame into an image not allocated with intrinsics()");
  if (fd_ < 0) {
    if (now_ns < next_retry_ns_) return false;
    if (Status ok = connect(); !ok) {
      stats_.last_error = ok.error().message;
      next_retry_ns_ = now_ns + config_.retry_interval_ns;
      return false;  // reported when it was lost
    }
    ++stats_.reconnects;
  }
  // Poll until a frame is taken or the deadline passes. The clock is not read here: a poll
  // that times out ends the wait; one that wakes without a usable frame (a skipped buffer, a
  // spurious wake-up) is followed by another, at most a ring's worth of times.
  const std::int64_t left_ns = std::max<std::int64_t>(0, deadline_ns - now_ns);
  const int timeout_ms = static_cast<int>(std::min<std::int64_t>((left_ns + kMsNs - 1) / kMsNs, 60'000));
  for (std::size_t attempt = 0; attempt < buffers_.size() + 2; ++attempt) {
    pollfd p{fd_, POLLIN, 0};
    const int ready = io_->poll(&p, 1, timeout_ms);
    if (ready < 0 && errno != EINTR) return lose(now_ns, std::string("poll: ") + std::strerror(errno));
    if (ready > 0 && (p.revents & (POLLERR | POLLHUP | POLLNVAL)) && !(p.revents & POLLIN))
      return lose(now_ns, "the device hung up");
    if (ready == 0) break;
    if (p.revents & POLLIN) {
      auto got = dequeue(now_ns, out);
      if (!got || *got) return got;
    }
  }
  ++stats_.timeouts;
  return false;
}

}  // namespace kiosk::hal::v4l2
