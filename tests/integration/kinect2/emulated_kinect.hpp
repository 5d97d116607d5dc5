// An emulated Kinect v2 for umockdev, driven through the real libusb-1.0: a sysfs device with
// the sensor's descriptors (../shared/reference/kinect2-protocol.md, appendix) and a usbdevfs
// ioctl handler that answers what libusb 1.0.26 issues (GET_CAPABILITIES, CLAIM/RELEASE,
// SETINTERFACE, SUBMITURB for control / bulk / iso, REAPURBNDELAY, DISCARDURB). Bulk carries
// the command protocol (every command the driver sends, answered from DeviceTables); the iso
// endpoint streams frames encoded by the forward model from a depth scene, paced at real time
// (8 packets per ms, 30 fps), with the faults a test asks for. Unplug is kernel-like: queued
// URBs come back with -ESHUTDOWN, every ioctl then gets ENODEV, and the node (a pty slave)
// hangs up so that libusb runs its disconnect path; replug adds a fresh device.
//
// The handler runs in umockdev's worker thread in this process and reads and writes the URBs
// and their buffers directly (the test binary is libusb's process): it must run under
// umockdev-wrapper (ensure_umockdev_preload() re-executes the test under it).
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "hal/kinect2/command_codec.hpp"
#include "hal/kinect2/raw_frame_encoder.hpp"

namespace kiosk::hal::kinect2::emulator {

// Re-executes the current program under umockdev-wrapper unless its preload is active.
void ensure_umockdev_preload(char** argv);

struct DeviceOptions {
  std::uint16_t product_id = 0x02D8;
  int speed_mbps = 5000;
  std::string serial = "057120633647";
  DeviceTables tables = make_synthetic_tables(17, "057120633647");
  bool has_depth_interface = true;  // false: the adapter hub's look
  int ready_after_polls = 2;        // READ_STATUS(0x90000) bit 0 from this poll on
  bool paced = true;                // iso URBs complete at real microframe time (never earlier)
  bool strict_bus_timing = false;   // microframes with no URB queued are lost (timing tests)
  // A scene that moves (the appliance's visit): render + encode on the emulator's own thread,
  // at most 30 times a second, and each new frame carries the newest finished image, as a real
  // sensor's imaging runs beside its USB side. Otherwise the scene is rendered and encoded when
  // a frame starts, inside the ioctl handler (exact per-frame content; only cheap for scenes
  // that do not change, which are encoded once).
  bool scene_thread = false;
};

// Per-packet fault: may change the length (shorten, empty), the bytes, or the iso status
// (0, or -EPROTO, -EPIPE, ...); mf is the packet's microframe since the stream started.
using PacketFault = std::function<void(std::uint64_t mf, std::size_t& length, int& status, std::uint8_t* data)>;

struct Faults {
  std::function<std::vector<int>(std::uint32_t sequence)> sub_image_plan;  // order of sub-images
  PacketFault packet;
  std::function<int(std::uint64_t urb_index)> iso_urb_status;  // whole-URB status (0 or -EPIPE ...)
  std::uint32_t never_complete_command = 0xFFFFFFFF;           // that command gets no completion
  int never_complete_times = 1 << 30;
  std::vector<std::uint8_t> firmware_answer;  // non-empty: sent instead
};

struct CommandSeen {
  std::uint32_t command = 0;
  std::vector<std::uint32_t> params;
};

struct ControlSeen {
  std::uint8_t request_type = 0, request = 0;
  std::uint16_t value = 0, index = 0, length = 0;
};

struct EmulatorCounters {
  std::uint64_t iso_urbs = 0, iso_packets = 0, frames_started = 0, microframes_without_urb = 0;
  std::uint64_t iso_rejected = 0;  // submits refused (alt 0, too long, ...)
};

class EmulatedKinect {
 public:
  // The scene: the depth (mm, kPixels) the sensor sees for frame `sequence` at t_s.
  using Scene = std::function<void(std::uint32_t sequence, double t_s, std::vector<std::uint16_t>& depth_mm)>;
  EmulatedKinect(DeviceOptions options, Scene scene);
  ~EmulatedKinect();

  void set_faults(Faults faults);
  void unplug();
  void replug();  // the same sensor again, as a new device on the bus

  std::vector<CommandSeen> commands() const;
  std::vector<ControlSeen> controls() const;
  std::vector<std::pair<int, int>> alt_settings() const;  // (interface, alt) in order
  EmulatorCounters counters() const;
  const DeviceOptions& options() const { return options_; }

  struct State;

 private:
  void add_device();
  void remove_device();
  DeviceOptions options_;
  std::unique_ptr<State> state_;
};

}  // namespace kiosk::hal::kinect2::emulator
