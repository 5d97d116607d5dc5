// The depth endpoint's isochronous transfers (EP 0x84): a pool kept in flight at all times
// (an endpoint with none queued loses its slot), each packet handed to a sink in libusb's
// event thread with its status, resubmitted at once. The default pool, 24 transfers x 64
// packets x 33 792 B (~52 MB), covers 192 ms of microframes: enough to ride out a 100 ms stall
// of the event thread. On a real box usbfs must allow it: usbcore.usbfs_memory_mb=256
// (board/ README); a refused submit says so.
#pragma once

#include <libusb.h>

#include <atomic>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include "core/result.hpp"

namespace kiosk::hal::kinect2 {

// 24 transfers x 64 packets (8 ms each): 192 ms in flight, a 100 ms stall is ridden out with
// room for a loaded host, and an eighth of the completions, resubmissions and wake-ups of
// 128 x 8 (under umockdev each is a round trip through its ioctl thread: 1 ms transfers could
// not be kept queued on a loaded machine). usbfs allows up to 128 packets per transfer.
struct IsoPoolSettings {
  int transfers = 24;
  int packets_per_transfer = 64;
  int packet_bytes = 33792;
};

struct IsoCounters {
  std::uint64_t transfers_completed = 0;
  std::uint64_t transfers_failed = 0;  // whole-transfer ERROR / STALL / OVERFLOW (resubmitted)
  std::uint64_t resubmit_failures = 0;
  std::uint64_t packets_bad_status = 0;
};

class IsoStream {
 public:
  using PacketSink = std::function<void(std::span<const std::uint8_t>, bool status_ok)>;
  // Allocates the pool (no submission yet). `name` names the sensor in errors.
  static Result<std::unique_ptr<IsoStream>> create(libusb_context* context, libusb_device_handle* handle,
                                                   const IsoPoolSettings& settings, PacketSink sink, std::string name);
  ~IsoStream();

  Status start();  // submits every transfer and starts the event thread
  // Cancels every transfer and waits (at most timeout) until all are back; false if some never
  // came back (the sensor vanished: libusb_close then drops them). The event thread keeps
  // running until stop_events().
  bool cancel_all(std::chrono::milliseconds timeout);
  void stop_events();

  bool gone() const { return gone_.load(std::memory_order_acquire); }
  int in_flight() const { return in_flight_.load(std::memory_order_acquire); }
  IsoCounters counters() const;
  // CPU time (ns) spent in the packet callbacks: the driver's share of the event thread.
  std::int64_t callback_cpu_ns() const { return callback_cpu_ns_.load(std::memory_order_relaxed); }
  // Test hook: the event thread sleeps this long once (a stalled host).
  void stall_events_once(std::chrono::milliseconds ms) { stall_ms_.store(static_cast<int>(ms.count())); }

 private:
  IsoStream() = default;
  static void LIBUSB_CALL on_transfer(libusb_transfer* t);
  void handle(libusb_transfer* t);
  void event_loop();

  libusb_context* context_ = nullptr;
  libusb_device_handle* handle_ = nullptr;
  IsoPoolSettings settings_;
  PacketSink sink_;
  std::string name_;
  std::vector<libusb_transfer*> transfers_;
  std::vector<std::uint8_t> buffer_;
  std::thread events_;
  std::atomic<bool> run_events_{false};
  std::atomic<bool> cancelling_{false};
  std::atomic<bool> gone_{false};
  std::atomic<int> in_flight_{0};
  std::atomic<int> stall_ms_{0};
  std::atomic<std::int64_t> callback_cpu_ns_{0};
  std::atomic<std::uint64_t> completed_{0}, failed_{0}, resubmit_failures_{0}, bad_packets_{0};
};

}  // namespace kiosk::hal::kinect2
