#include "hal/kinect2/usb_device.hpp"

#include <libusb.h>

#include <chrono>
#include <thread>

#include "hal/kinect2/record_file.hpp"

namespace kiosk::hal::kinect2 {

std::string usb_error_name(int code) { return libusb_error_name(code); }

namespace {

std::string speed_name(int speed) {
  switch (speed) {
    case LIBUSB_SPEED_LOW:
      return "low speed (1.5 Mb/s)";
    case LIBUSB_SPEED_FULL:
      return "full speed (12 Mb/s)";
    case LIBUSB_SPEED_HIGH:
      return "high speed (480 Mb/s)";
    case LIBUSB_SPEED_SUPER:
      return "SuperSpeed (5000 Mb/s)";
    case LIBUSB_SPEED_SUPER_PLUS:
      return "SuperSpeed+ (10000 Mb/s)";
    default:
      return "unknown speed";
  }
}

int speed_mbps(int speed) {
  switch (speed) {
    case LIBUSB_SPEED_LOW:
      return 1;
    case LIBUSB_SPEED_FULL:
      return 12;
    case LIBUSB_SPEED_HIGH:
      return 480;
    case LIBUSB_SPEED_SUPER:
      return 5000;
    case LIBUSB_SPEED_SUPER_PLUS:
      return 10000;
    default:
      return 0;
  }
}

std::string bus_path(libusb_device* dev) {
  std::uint8_t ports[8];
  const int n = libusb_get_port_numbers(dev, ports, 8);
  std::string path = std::to_string(libusb_get_bus_number(dev));
  for (int i = 0; i < n; ++i) path += (i == 0 ? "-" : ".") + std::to_string(ports[i]);
  if (n <= 0) path += "-" + std::to_string(libusb_get_device_address(dev));
  return path;
}

bool is_kinect_id(const libusb_device_descriptor& d) {
  if (d.idVendor != kVendorId) return false;
  for (std::uint16_t pid : kProductIds)
    if (d.idProduct == pid) return true;
  return false;
}

// The depth interface: interface 1, alt 1, iso IN 0x84. The adapter hub has none.
bool has_depth_interface(libusb_device* dev) {
  libusb_config_descriptor* config = nullptr;
  if (libusb_get_config_descriptor_by_value(dev, kConfiguration, &config) != 0 || !config) return false;
  bool found = false;
  for (int i = 0; i < config->bNumInterfaces && !found; ++i) {
    const libusb_interface& itf = config->interface[i];
    for (int a = 0; a < itf.num_altsetting && !found; ++a) {
      const libusb_interface_descriptor& alt = itf.altsetting[a];
      if (alt.bInterfaceNumber != kDepthInterface || alt.bAlternateSetting != kDepthAltOn) continue;
      for (int e = 0; e < alt.bNumEndpoints; ++e)
        if (alt.endpoint[e].bEndpointAddress == kDepthEndpoint &&
            (alt.endpoint[e].bmAttributes & 3) == LIBUSB_TRANSFER_TYPE_ISOCHRONOUS)
          found = true;
    }
  }
  libusb_free_config_descriptor(config);
  return found;
}

std::string read_serial(libusb_device* dev, std::uint8_t index) {
  if (index == 0) return "";
  libusb_device_handle* h = nullptr;
  if (libusb_open(dev, &h) != 0) return "";
  unsigned char buf[64] = {};
  const int n = libusb_get_string_descriptor_ascii(h, index, buf, sizeof buf - 1);
  libusb_close(h);
  return n > 0 ? std::string(reinterpret_cast<char*>(buf), static_cast<std::size_t>(n)) : "";
}

struct DeviceList {
  libusb_device** devices = nullptr;
  ssize_t count = 0;
  ~DeviceList() {
    if (devices) libusb_free_device_list(devices, 1);
  }
};

class LibusbBulkPipe final : public BulkPipe {
 public:
  explicit LibusbBulkPipe(libusb_device_handle* h) : handle_(h) {}
  TransferResult write(std::span<const std::uint8_t> bytes, unsigned timeout_ms) override {
    return transfer(kCommandOutEndpoint, const_cast<std::uint8_t*>(bytes.data()), bytes.size(), timeout_ms);
  }
  TransferResult read(std::span<std::uint8_t> bytes, unsigned timeout_ms) override {
    return transfer(kCommandInEndpoint, bytes.data(), bytes.size(), timeout_ms);
  }

 private:
  TransferResult transfer(unsigned char endpoint, std::uint8_t* data, std::size_t size, unsigned timeout_ms) {
    int done = 0;
    const int rc = libusb_bulk_transfer(handle_, endpoint, data, static_cast<int>(size), &done, timeout_ms);
    TransferResult r;
    r.bytes = static_cast<std::size_t>(done);
    if (rc == 0) return r;
    r.detail = libusb_error_name(rc);
    r.status = rc == LIBUSB_ERROR_TIMEOUT     ? TransferStatus::kTimeout
               : rc == LIBUSB_ERROR_NO_DEVICE ? TransferStatus::kNoDevice
                                              : TransferStatus::kError;
    return r;
  }
  libusb_device_handle* handle_;
};

std::string usb_failure(const std::string& name, const char* step, int rc) {
  std::string msg = name + ": " + step + " failed (" + libusb_error_name(rc) + ")";
  if (rc == LIBUSB_ERROR_ACCESS)
    msg += "; no permission: install the udev rule of board/ (MODE/GROUP for 045e:02c4/02d8)";
  if (rc == LIBUSB_ERROR_BUSY) msg += "; another process or kernel driver holds the interface";
  return msg;
}

}  // namespace

Result<std::unique_ptr<UsbContext>> UsbContext::create() {
  auto c = std::unique_ptr<UsbContext>(new UsbContext());
  const int rc = libusb_init(&c->ctx_);
  if (rc != 0) return make_error(std::string("kinect2: libusb_init failed (") + libusb_error_name(rc) + ")");
  return c;
}

UsbContext::~UsbContext() {
  if (ctx_) libusb_exit(ctx_);
}

namespace {

// Sensors with their libusb devices (referenced by the list).
std::vector<std::pair<SensorInfo, libusb_device*>> find_sensors(const DeviceList& list) {
  std::vector<std::pair<SensorInfo, libusb_device*>> out;
  for (ssize_t i = 0; i < list.count; ++i) {
    libusb_device* dev = list.devices[i];
    libusb_device_descriptor d;
    if (libusb_get_device_descriptor(dev, &d) != 0 || !is_kinect_id(d) || !has_depth_interface(dev)) continue;
    SensorInfo info;
    info.product_id = d.idProduct;
    const int speed = libusb_get_device_speed(dev);
    info.speed_mbps = speed_mbps(speed);
    info.speed_name = speed_name(speed);
    info.bus_path = bus_path(dev);
    info.serial = read_serial(dev, d.iSerialNumber);
    out.emplace_back(info, dev);
  }
  return out;
}

}  // namespace

Result<std::vector<SensorInfo>> list_sensors(UsbContext& context) {
  DeviceList list;
  list.count = libusb_get_device_list(context.get(), &list.devices);
  if (list.count < 0)
    return make_error(std::string("kinect2: cannot list USB devices (") +
                      libusb_error_name(static_cast<int>(list.count)) + ")");
  std::vector<SensorInfo> out;
  for (auto& [info, dev] : find_sensors(list)) out.push_back(info);
  return out;
}

Result<std::unique_ptr<UsbSensor>> UsbSensor::open(UsbContext& context, const std::string& serial) {
  DeviceList list;
  list.count = libusb_get_device_list(context.get(), &list.devices);
  if (list.count < 0)
    return make_error(std::string("kinect2: cannot list USB devices (") +
                      libusb_error_name(static_cast<int>(list.count)) + ")");
  const auto sensors = find_sensors(list);
  const std::pair<SensorInfo, libusb_device*>* chosen = nullptr;
  std::string seen;
  for (const auto& s : sensors) {
    seen += (seen.empty() ? "" : ", ") + (s.first.serial.empty() ? std::string("(no serial)") : s.first.serial);
    if (!chosen && (serial.empty() || s.first.serial == serial)) chosen = &s;
  }
  if (!chosen) {
    if (sensors.empty())
      return make_error("kinect2: no Kinect v2 sensor found (USB 045e:02d8 / 02c4 / 02d9 with a depth interface)");
    return make_error("kinect2: no sensor with serial " + serial + " (found: " + seen + ")");
  }
  auto s = std::unique_ptr<UsbSensor>(new UsbSensor());
  s->info_ = chosen->first;
  s->name_ = "kinect2 " + (s->info_.serial.empty() ? s->info_.bus_path : s->info_.serial);
  if (!s->info_.usb3())
    return make_error(s->name_ + " at " + s->info_.bus_path + ": on a " + s->info_.speed_name +
                      " port; the sensor streams only at SuperSpeed (5000 Mb/s): plug it into a USB 3 port");
  int rc = LIBUSB_ERROR_BUSY;
  for (int attempt = 0; attempt < 10 && rc == LIBUSB_ERROR_BUSY; ++attempt) {
    rc = libusb_open(chosen->second, &s->handle_);
    if (rc == LIBUSB_ERROR_BUSY) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  if (rc != 0) return make_error(usb_failure(s->name_, "open", rc));
  s->pipe_ = std::make_unique<LibusbBulkPipe>(s->handle_);
  s->channel_ = std::make_unique<CommandChannel>(*s->pipe_, s->name_);
  if (auto st = s->open_sequence(); !st) return st.error();
  return s;
}

Status UsbSensor::control(std::uint8_t request_type, std::uint8_t request, std::uint16_t value, std::uint16_t index,
                          const char* what) {
  const int rc = libusb_control_transfer(handle_, request_type, request, value, index, nullptr, 0, kControlTimeoutMs);
  if (rc == LIBUSB_ERROR_NO_DEVICE) gone_ = true;
  if (rc < 0) return make_error(usb_failure(name_, what, rc));
  return {};
}

Status UsbSensor::function_suspend(bool suspend) {
  return control(LIBUSB_RECIPIENT_INTERFACE, kSetFeature, kFeatureFunctionSuspend,
                 static_cast<std::uint16_t>((suspend ? kSuspendOptions : 0) << 8 | kControlInterface),
                 suspend ? "FUNCTION_SUSPEND(suspend)" : "FUNCTION_SUSPEND(resume)");
}

Status UsbSensor::open_sequence() {
  int config = 0;
  int rc = libusb_get_configuration(handle_, &config);
  if (rc != 0) return make_error(usb_failure(name_, "get_configuration", rc));
  if (config != kConfiguration && (rc = libusb_set_configuration(handle_, kConfiguration)) != 0)
    return make_error(usb_failure(name_, "set_configuration(1)", rc));
  for (int itf : {kControlInterface, kDepthInterface}) {
    if ((rc = libusb_claim_interface(handle_, itf)) != 0)
      return make_error(usb_failure(name_, itf == 0 ? "claim interface 0" : "claim interface 1", rc));
    claimed_[itf] = true;
  }
  if (auto s = control(LIBUSB_RECIPIENT_DEVICE, kSetIsochDelay, kIsochDelayNs, 0, "SET_ISOCH_DELAY(40)"); !s) return s;
  if ((rc = libusb_set_interface_alt_setting(handle_, kDepthInterface, kDepthAltOff)) != 0)
    return make_error(usb_failure(name_, "interface 1 alt 0", rc));
  if (auto s = control(LIBUSB_RECIPIENT_DEVICE, kSetFeature, kFeatureU1Enable, 0, "SET_FEATURE(U1_ENABLE)"); !s)
    return s;
  if (auto s = control(LIBUSB_RECIPIENT_DEVICE, kSetFeature, kFeatureU2Enable, 0, "SET_FEATURE(U2_ENABLE)"); !s)
    return s;
  if (auto s = function_suspend(true); !s) return s;
  const int per_interval = libusb_get_max_iso_packet_size(libusb_get_device(handle_), kDepthEndpoint);
  if (per_interval < kMinBytesPerInterval)
    return make_error(name_ + ": depth endpoint 0x84 carries " + std::to_string(per_interval) +
                      " bytes per interval (needs 33792)");
  return {};
}

Status UsbSensor::set_mode(std::uint32_t on, std::uint32_t param) {
  const std::uint32_t params[4] = {on, param, 0, 0};
  return channel_->run_simple(Command::kSetMode, params);
}

Result<std::span<const std::uint8_t>> UsbSensor::read_page(std::uint32_t page, std::uint32_t min_bytes) {
  const std::uint32_t params[1] = {page};
  return channel_->run(Command::kReadDataPage, page == kPageSerial ? kSerialPageBytes : kLargePageBytes, min_bytes,
                       params);
}

Status UsbSensor::wait_until_ready() {
  const std::uint32_t address[1] = {kStatusReadyAddress};
  for (int i = 0; i < 50; ++i) {
    auto r = channel_->run(Command::kReadStatus, kStatusBytes, kStatusBytes, address);
    if (!r) return r.error();
    if ((*r)[0] & 1) return {};
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return make_error(name_ + ": READ_STATUS(0x90000): not ready after 5 s");
}

Result<FirmwareVersions> UsbSensor::read_firmware() {
  if (auto s = function_suspend(false); !s) return s.error();
  auto fw = channel_->run(Command::kReadFirmwareVersions, kFirmwareResponseBytes, 16 * (kMainFirmwareRecord + 1));
  if (!fw) return fw.error();
  auto versions = parse_firmware_versions(*fw);
  (void)function_suspend(true);
  if (!versions) return make_error(name_ + ": " + versions.error().message);
  return versions;
}

Result<DeviceTables> UsbSensor::start(RecordedResponses* keep) {
  if (auto s = function_suspend(false); !s) return s.error();
  DeviceTables t;
  auto fw = channel_->run(Command::kReadFirmwareVersions, kFirmwareResponseBytes, 16 * (kMainFirmwareRecord + 1));
  if (!fw) return fw.error();
  auto versions = parse_firmware_versions(*fw);
  if (!versions) return make_error(name_ + ": " + versions.error().message);
  t.firmware = *versions;
  if (keep) keep->firmware.assign(fw->begin(), fw->end());
  if (auto hw = channel_->run(Command::kReadHardwareInfo, kHardwareInfoBytes, 1); !hw) return hw.error();
  auto page1 = read_page(kPageSerial, 2);
  if (!page1) return page1.error();
  auto serial = parse_serial_page(*page1);
  if (!serial) return make_error(name_ + ": " + serial.error().message);
  t.serial = *serial;
  if (keep) keep->serial_page.assign(page1->begin(), page1->end());
  auto page3 = read_page(kPageDepthParams, kDepthParamsMinBytes);
  if (!page3) return page3.error();
  auto params = parse_depth_params(*page3);
  if (!params) return make_error(name_ + ": " + params.error().message);
  t.params = *params;
  if (keep) keep->depth_params.assign(page3->begin(), page3->end());
  auto page2 = read_page(kPageP0Tables, kP0PageMinBytes);
  if (!page2) return page2.error();
  auto p0 = parse_p0_tables(*page2);
  if (!p0) return make_error(name_ + ": " + p0.error().message);
  t.p0 = std::move(*p0);
  if (keep) keep->p0_page.assign(page2->begin(), page2->end());
  if (auto s = set_mode(1, kModeParamA); !s) return s.error();
  if (auto s = set_mode(0); !s) return s.error();
  if (auto s = wait_until_ready(); !s) return s.error();
  if (auto s = channel_->run_simple(Command::kInitStreams); !s) return s.error();
  if (int rc = libusb_set_interface_alt_setting(handle_, kDepthInterface, kDepthAltOn); rc != 0)
    return make_error(usb_failure(name_, "interface 1 alt 1", rc));
  streaming_ = true;
  const std::uint32_t ready[1] = {kStatusReadyAddress};
  if (auto r = channel_->run(Command::kReadStatus, kStatusBytes, kStatusBytes, ready); !r) return r.error();
  const std::uint32_t on[1] = {1};
  if (auto s = channel_->run_simple(Command::kSetStreaming, on); !s) return s.error();
  // The rest of the captured start sequence; the driver does not depend on their answers.
  const std::uint32_t other[1] = {kStatus0x100007};
  (void)set_mode(1, kModeParamA);
  (void)channel_->run(Command::kReadData0x26, kData0x26Bytes, 0);
  (void)channel_->run(Command::kReadStatus, kStatusBytes, 0, other);
  (void)set_mode(1, kModeParamB);
  (void)channel_->run(Command::kReadData0x26, kData0x26Bytes, 0);
  if (channel_->device_gone()) return make_error(name_ + ": sensor gone during the start sequence");
  return t;
}

Status UsbSensor::stop() {
  if (!streaming_) return {};
  streaming_ = false;
  if (gone()) return make_error(name_ + ": sensor gone");
  // libusb 1.0.26 aborts on an alt-setting change after an unplug (issue #1199): only while here.
  if (int rc = libusb_set_interface_alt_setting(handle_, kDepthInterface, kDepthAltOff); rc != 0) {
    if (rc == LIBUSB_ERROR_NO_DEVICE) gone_ = true;
    return make_error(usb_failure(name_, "interface 1 alt 0", rc));
  }
  (void)set_mode(1, kModeParamA);
  (void)set_mode(0);
  Status stopped = channel_->run_simple(Command::kStop);
  const std::uint32_t off[1] = {0};
  (void)channel_->run_simple(Command::kSetStreaming, off);
  (void)function_suspend(true);
  return stopped;
}

UsbSensor::~UsbSensor() {
  if (!handle_) return;
  if (!gone()) {
    (void)stop();
    (void)set_mode(1, kModeParamA);
    (void)set_mode(0);
  }
  for (int itf : {kDepthInterface, kControlInterface})
    if (claimed_[itf]) libusb_release_interface(handle_, itf);
  libusb_close(handle_);
}

}  // namespace kiosk::hal::kinect2
