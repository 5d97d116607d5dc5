// Kinect2DepthSource: hal::DepthSource over a Kinect v2 on USB 3. open() finds the sensor (by
// serial when given), runs the open and start sequences, reads the device tables and keeps the
// iso pool in flight; libusb's event thread assembles frames (frame_assembler.hpp) and hands
// the newest complete one over (a frame not taken in time is dropped and counted); read_frame()
// waits for it and decodes it to millimetres on the caller's thread (the depth worker).
//
// Unplug: a transfer or command reporting NO_DEVICE, the pool running dry, or no frame for
// frame_timeout_ms marks the sensor gone; read_frame() then returns an error saying so, and
// every reconnect_interval_ms tries to find and start the sensor again (a fresh libusb context
// each time); once it streams, frames flow again and tracking resumes on its own.
#pragma once

#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>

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
  int reconnect_interval_ms = 1000;
  int frame_timeout_ms = 2000;
};

struct Kinect2Stats {
  AssemblerCounters assembler;
  IsoCounters iso;
  std::uint64_t frames_decoded = 0;
  std::uint64_t frames_dropped_busy = 0;  // complete frames replaced before read_frame took them
  std::uint64_t disconnects = 0;
  std::uint64_t reconnects = 0;
  std::uint64_t command_retries = 0;
  std::int64_t decode_cpu_ns = 0;          // read_frame's thread, decoding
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

  bool connected() const;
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

  Kinect2Settings settings_;
  tracking::DepthIntrinsics intrinsics_;
  DeviceTables tables_;
  SensorInfo info_;
  std::unique_ptr<DepthDecoder> decoder_;
  std::unique_ptr<UsbContext> context_;
  std::unique_ptr<UsbSensor> sensor_;
  std::unique_ptr<IsoStream> iso_;
  FrameAssembler assembler_;

  mutable std::mutex mutex_;  // guards ready_, fresh_, dropped_busy_, last_frame_time_
  std::condition_variable frame_ready_;
  RawFrame ready_, decoding_;
  bool fresh_ = false;
  std::uint64_t dropped_busy_ = 0;
  std::chrono::steady_clock::time_point last_frame_time_;

  bool connected_ = false;
  std::chrono::steady_clock::time_point next_retry_;
  std::string gone_reason_;
  std::uint64_t frames_decoded_ = 0, disconnects_ = 0, reconnects_ = 0, retries_before_ = 0;
  std::int64_t decode_cpu_ns_ = 0, callback_cpu_before_ns_ = 0;
  IsoCounters iso_before_;
  bool have_anchor_ = false;
  std::int64_t anchor_ns_ = 0;
  std::uint32_t anchor_ticks_ = 0;
  std::int64_t ticks_since_anchor_ = 0;
};

}  // namespace kiosk::hal::kinect2
