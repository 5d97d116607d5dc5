// Kinect2DepthSource: hal::DepthSource over a Kinect v2 on USB 3. open() finds the sensor (by
// serial when given), runs the open and start sequences, reads the device tables and keeps the
// iso pool in flight; libusb's event thread assembles frames (frame_assembler.hpp) and hands
// the newest complete one to the driver's depth worker thread, which decodes it to millimetres
// and hands the result to read_frame() (the caller: the tracking worker). Both hand-offs are
// one slot, newest wins, a frame replaced before it was taken is dropped and counted: libusb's
// event thread never waits for decoding, decoding never waits for the reader.
//
// Unplug: a transfer or command reporting NO_DEVICE, the pool running dry, or no frame for
// frame_timeout_ms marks the sensor gone; read_frame() then returns an error saying so, and
// every reconnect_interval_ms tries to find and start the sensor again (a fresh libusb context
// each time); once it streams, frames flow again and tracking resumes on its own.
#pragma once

#include <chrono>
#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "hal/depth_source.hpp"
#include "hal/kinect2/depth_decoder.hpp"
#include "hal/kinect2/frame_assembler.hpp"
#include "hal/kinect2/iso_stream.hpp"
#include "hal/kinect2/usb_device.hpp"

namespace kiosk::hal::kinect2 {

struct Kinect2Settings {
  std::string serial;  // "" = the only (first) sensor
  DecoderSettings decoder;
  tracking::SensorPose pose;
  IsoPoolSettings pool;
  bool decode_thread = true;  // false: decode on read_frame's thread (the fuzz / replay path)
  int reconnect_interval_ms = 1000;
  int frame_timeout_ms = 2000;
};

struct Kinect2Stats {
  AssemblerCounters assembler;
  IsoCounters iso;
  std::uint64_t frames_decoded = 0;
  std::uint64_t frames_dropped_busy = 0;    // complete frames replaced before decoding or reading took them
  std::uint64_t frames_dropped_unread = 0;  // of those: decoded, replaced before read_frame took them
  std::uint64_t disconnects = 0;
  std::uint64_t reconnects = 0;
  std::uint64_t command_retries = 0;
  std::int64_t decode_cpu_ns = 0;          // the depth worker thread, decoding
  std::int64_t event_callback_cpu_ns = 0;  // libusb's event thread, in the driver's callbacks
  bool connected = false;
  std::string last_error;
};

class Kinect2DepthSource final : public DepthSource {
 public:
  static Result<std::unique_ptr<Kinect2DepthSource>> open(const Kinect2Settings& settings);
  ~Kinect2DepthSource() override;

  tracking::DepthIntrinsics intrinsics() const override { return intrinsics_; }
  tracking::SensorPose pose() const override { return settings_.pose; }
  Result<bool> read_frame(std::int64_t now_ns, std::int64_t deadline_ns, tracking::DepthImage& out) override;

  bool connected() const override;
  std::string problem() const override;
  Kinect2Stats stats() const;
  const DeviceTables& tables() const { return tables_; }
  const SensorInfo& sensor_info() const { return info_; }
  // Test hook: libusb's event thread stalls once for this long.
  void stall_event_thread_once(std::chrono::milliseconds ms);

 private:
  explicit Kinect2DepthSource(const Kinect2Settings& settings);
  Status connect();
  void disconnect(const std::string& why);
  void on_packet(std::span<const std::uint8_t> data, bool ok);
  std::string health_problem(std::chrono::steady_clock::time_point now) const;
  std::int64_t timestamp_of(std::uint32_t device_ticks, std::int64_t now_ns);
  void start_decode_worker();
  void stop_decode_worker();
  void decode_worker();
  Result<bool> take_decoded(std::int64_t now_ns, std::int64_t deadline_ns, tracking::DepthImage& out);
  Result<bool> decode_inline(std::int64_t now_ns, std::int64_t deadline_ns, tracking::DepthImage& out);

  Kinect2Settings settings_;
  tracking::DepthIntrinsics intrinsics_;
  DeviceTables tables_;
  SensorInfo info_;
  std::unique_ptr<DepthDecoder> decoder_;
  std::unique_ptr<UsbContext> context_;
  std::unique_ptr<UsbSensor> sensor_;
  std::unique_ptr<IsoStream> iso_;
  FrameAssembler assembler_;

  mutable std::mutex mutex_;               // guards the hand-offs below and last_frame_time_
  std::condition_variable frame_ready_;    // a raw frame for the decode worker (or inline decode)
  std::condition_variable decoded_ready_;  // a decoded frame for read_frame
  RawFrame ready_, decoding_;
  bool fresh_ = false;
  std::uint64_t dropped_busy_ = 0, dropped_unread_ = 0;
  std::chrono::steady_clock::time_point last_frame_time_;
  // Decoded frames: the worker writes decoded_work_, swaps it with decoded_ready_frame_ (fresh
  // flag set); read_frame swaps that with decoded_taken_ and copies from it outside the lock.
  struct Decoded {
    std::vector<std::uint16_t> depth_mm;
    std::uint32_t device_timestamp = 0;
  };
  Decoded decoded_work_, decoded_ready_frame_, decoded_taken_;
  bool decoded_fresh_ = false;
  bool stop_worker_ = false;
  std::thread worker_;

  std::atomic<bool> connected_{false};
  std::string problem_;  // why the sensor is gone; guarded by mutex_ for problem()
  std::chrono::steady_clock::time_point next_retry_;
  std::string gone_reason_;
  std::atomic<std::uint64_t> frames_decoded_{0};  // by the worker (or inline)
  std::atomic<std::int64_t> decode_cpu_ns_{0};
  std::uint64_t frames_read_ = 0, disconnects_ = 0, reconnects_ = 0, retries_before_ = 0;
  std::int64_t callback_cpu_before_ns_ = 0;
  IsoCounters iso_before_;
  bool have_anchor_ = false;
  std::int64_t anchor_ns_ = 0;
  std::uint32_t anchor_ticks_ = 0;
  std::int64_t ticks_since_anchor_ = 0;
};

}  // namespace kiosk::hal::kinect2
