// One command transaction over the bulk pipe pair (§2.2): request on 0x02, the payload (when
// the command has one) and the 16-byte completion on 0x81. Sequence numbers increase per
// request; a timeout, a premature or a wrong completion is retried once with a new sequence
// number; a stale completion of an earlier request is skipped. Errors name the device and the
// command. BulkPipe is the seam: libusb in usb_device.cpp, fakes in the unit tests.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/result.hpp"
#include "hal/kinect2/command_codec.hpp"

namespace kiosk::hal::kinect2 {

enum class TransferStatus { kOk, kTimeout, kNoDevice, kError };

struct TransferResult {
  TransferStatus status = TransferStatus::kOk;
  std::size_t bytes = 0;
  std::string detail;  // libusb's error name when not ok
};

class BulkPipe {
 public:
  virtual ~BulkPipe() = default;
  virtual TransferResult write(std::span<const std::uint8_t> bytes, unsigned timeout_ms) = 0;
  virtual TransferResult read(std::span<std::uint8_t> bytes, unsigned timeout_ms) = 0;
};

class CommandChannel {
 public:
  // `device` names the sensor in errors ("kinect2 057120633647"). Allocates the response
  // buffer (the largest page) once.
  CommandChannel(BulkPipe& pipe, std::string device);

  // Runs `command`; on success the payload (at least min_response_bytes of it) is returned,
  // valid until the next run(). max_response_bytes = 0: no payload phase.
  Result<std::span<const std::uint8_t>> run(Command command, std::uint32_t max_response_bytes,
                                            std::uint32_t min_response_bytes,
                                            std::span<const std::uint32_t> params = {});
  Status run_simple(Command command, std::span<const std::uint32_t> params = {});

  bool device_gone() const { return gone_; }
  std::uint32_t next_sequence() const { return sequence_; }
  std::uint64_t retries() const { return retries_; }

 private:
  struct Attempt {
    Status status;
    bool retryable = false;
    std::size_t payload_bytes = 0;
  };
  Attempt attempt(Command command, std::uint32_t max_response_bytes, std::uint32_t min_response_bytes,
                  std::span<const std::uint32_t> params, const std::string& what);
  Attempt read_payload(std::uint32_t max_response_bytes, std::uint32_t min_response_bytes, std::uint32_t sequence,
                       const std::string& what);
  Attempt read_completion(std::uint32_t sequence, const std::string& what);
  Attempt transfer_failure(const TransferResult& r, const std::string& what, const char* phase);

  BulkPipe* pipe_;
  std::string device_;
  std::vector<std::uint8_t> response_;
  std::array<std::uint8_t, 64> completion_{};
  std::uint32_t sequence_ = 0;
  std::uint64_t retries_ = 0;
  bool gone_ = false;
};

}  // namespace kiosk::hal::kinect2
