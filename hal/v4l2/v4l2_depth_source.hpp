// V4l2DepthSource: hal::DepthSource on a V4L2 capture node streaming 16-bit depth (a RealSense
// D4xx depth node through uvcvideo gives Z16). At open: QUERYCAP (capture + streaming), the
// format among those the node offers, S_FMT at the board's size (a driver that changes it is
// refused), S_PARM for the rate, a ring of mmap buffers queued, STREAMON. read_frame() polls
// until its deadline, dequeues, converts into the caller's DepthImage (depth units applied)
// and queues the buffer again: no allocation per frame.
//
// Device loss (ENODEV / a hang-up: the camera unplugged) is returned as an error once, counted
// in stats(), and the node is reopened every retry_interval_ns from read_frame(), which
// returns false meanwhile (the tracker sees nobody). Sequence gaps (frames the driver dropped)
// are counted; short or error-flagged buffers are skipped and counted.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/result.hpp"
#include "hal/depth_source.hpp"
#include "hal/v4l2/depth_convert.hpp"
#include "hal/v4l2/v4l2_config.hpp"
#include "hal/v4l2/v4l2_io.hpp"

namespace kiosk::hal::v4l2 {

struct V4l2Stats {
  std::uint64_t frames = 0;         // converted and handed over
  std::uint64_t sequence_gaps = 0;  // frames missing between two dequeued ones
  std::uint64_t short_buffers = 0;  // fewer bytes than the image needs (skipped)
  std::uint64_t error_buffers = 0;  // V4L2_BUF_FLAG_ERROR (skipped)
  std::uint64_t timeouts = 0;       // deadline passed without a frame
  std::uint32_t losses = 0;         // device went away
  std::uint32_t reconnects = 0;
  bool streaming = false;
  std::string last_error;
};

// What the open negotiated.
struct V4l2Stream {
  std::string driver, card, bus_info;
  std::uint32_t pixel_format = 0;
  std::uint32_t bytes_per_line = 0;
  std::uint32_t size_image = 0;
  double fps = 0;        // as the driver set it
  int buffer_count = 0;  // as the driver gave them
};

class V4l2DepthSource final : public DepthSource {
 public:
  // `io` outlives the source (SystemV4l2Io for the kernel). Errors name the config key and the
  // device: "depth.format: /dev/video2 (uvcvideo, Intel RealSense...) offers YUYV, Y8I , not Z16 ".
  static Result<std::unique_ptr<V4l2DepthSource>> open(V4l2DepthConfig config, V4l2Io& io);
  // On the kernel (SystemV4l2Io).
  static Result<std::unique_ptr<V4l2DepthSource>> open(V4l2DepthConfig config);
  ~V4l2DepthSource() override;

  tracking::DepthIntrinsics intrinsics() const override { return config_.intrinsics; }
  tracking::SensorPose pose() const override { return config_.pose; }
  Result<bool> read_frame(std::int64_t now_ns, std::int64_t deadline_ns, tracking::DepthImage& out) override;

  const V4l2Stats& stats() const { return stats_; }
  const V4l2Stream& stream() const { return stream_; }

 private:
  struct Buffer {
    void* data = nullptr;
    std::size_t length = 0;
  };
  V4l2DepthSource(V4l2DepthConfig config, V4l2Io& io);
  Status connect();
  Status negotiate();
  Status map_buffers();
  void disconnect();
  Error lose(std::int64_t now_ns, const std::string& why);
  Result<bool> dequeue(std::int64_t now_ns, tracking::DepthImage& out);
  bool take(const v4l2_buffer& b, std::int64_t now_ns, tracking::DepthImage& out);
  std::string where() const;

  V4l2DepthConfig config_;
  V4l2Io* io_;
  std::string path_;
  int fd_ = -1;
  std::vector<Buffer> buffers_;  // the mmap ring, set up at open
  DepthLayout layout_;
  DepthConverter converter_{DepthLayout{}};  // rebuilt when the row pitch is known
  V4l2Stream stream_;
  V4l2Stats stats_;
  bool have_sequence_ = false;
  std::uint32_t last_sequence_ = 0;
  std::int64_t next_retry_ns_ = 0;
};

}  // namespace kiosk::hal::v4l2
