// The Kinect v2 over libusb-1.0: finding sensors (VID 045e, PIDs 02d8 / 02c4 / 02d9, and only
// devices whose configuration has the depth interface), the open sequence of §1.4 (no reset:
// it would also drop the microphone's ALSA card), the command protocol over bulk, the start
// and stop sequences of §2.5. One UsbSensor is one opened sensor; errors name it.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/result.hpp"
#include "hal/kinect2/command_channel.hpp"
#include "hal/kinect2/command_codec.hpp"

struct libusb_context;
struct libusb_device;
struct libusb_device_handle;

namespace kiosk::hal::kinect2 {

// A libusb context (one per source; recreated on reconnect so that the device list is fresh).
class UsbContext {
 public:
  static Result<std::unique_ptr<UsbContext>> create();
  ~UsbContext();
  libusb_context* get() const { return ctx_; }

 private:
  libusb_context* ctx_ = nullptr;
};

struct SensorInfo {
  std::string serial;  // iSerialNumber ("" when it could not be read)
  std::uint16_t product_id = 0;
  int speed_mbps = 0;      // 5000 SuperSpeed, 480 high speed, ...
  std::string speed_name;  // "SuperSpeed (5000 Mb/s)"
  std::string bus_path;    // "1-2.1": bus, then the port chain
  bool usb3() const { return speed_mbps >= 5000; }
};

// Every Kinect v2 sensor on the bus (the adapter hub and other devices are skipped).
Result<std::vector<SensorInfo>> list_sensors(UsbContext& context);

class UsbSensor {
 public:
  // Opens the sensor with `serial` ("" = the only / first one): refuses one on a USB 2 port
  // (naming the speed), claims interfaces 0 and 1, SET_ISOCH_DELAY, alt 0, U1/U2, suspends the
  // video function, checks the depth endpoint's bytes per interval.
  static Result<std::unique_ptr<UsbSensor>> open(UsbContext& context, const std::string& serial);
  ~UsbSensor();

  // Start sequence up to (not including) submitting the iso transfers: reads the firmware,
  // serial, depth parameters and P0 tables, waits until ready, starts the depth stream.
  Result<DeviceTables> start(RecordedResponses* keep = nullptr);
  // Only the firmware versions (for listing sensors without starting them).
  Result<FirmwareVersions> read_firmware();
  // Stop sequence (after the transfers are back); skips the alt setting once the sensor is gone.
  Status stop();
  void mark_gone() { gone_ = true; }
  bool gone() const { return gone_ || channel_->device_gone(); }

  const SensorInfo& info() const { return info_; }
  const std::string& name() const { return name_; }
  libusb_device_handle* handle() const { return handle_; }
  std::uint64_t command_retries() const { return channel_->retries(); }

 private:
  UsbSensor() = default;
  Status open_sequence();
  Status control(std::uint8_t request_type, std::uint8_t request, std::uint16_t value, std::uint16_t index,
                 const char* what);
  Status function_suspend(bool suspend);
  Status set_mode(std::uint32_t on, std::uint32_t param = 0);
  Status wait_until_ready();
  Result<std::span<const std::uint8_t>> read_page(std::uint32_t page, std::uint32_t min_bytes);

  SensorInfo info_;
  std::string name_;
  libusb_device_handle* handle_ = nullptr;
  std::unique_ptr<BulkPipe> pipe_;
  std::unique_ptr<CommandChannel> channel_;
  bool claimed_[2] = {false, false};
  bool gone_ = false;
  bool streaming_ = false;
};

// libusb_error -> "LIBUSB_ERROR_TIMEOUT" etc.
std::string usb_error_name(int code);

}  // namespace kiosk::hal::kinect2
