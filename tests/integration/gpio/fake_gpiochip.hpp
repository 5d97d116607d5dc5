// FakeGpioChip: an emulated GPIO character device for the real, unmodified libgpiod 1.6, built on
// umockdev (the test process runs with libumockdev-preload.so; see README.md). It answers the
// GPIO uAPI v1 ioctls libgpiod 1.6 issues, from the kernel's <linux/gpio.h>:
//   GPIO_GET_CHIPINFO_IOCTL    name, label, number of lines
//   GPIO_GET_LINEINFO_IOCTL    a line's name, consumer and flags (EINVAL past the last line)
//   GPIO_GET_LINEEVENT_IOCTL   both-edge requests; the event fd is a pipe's read end, into which
//                              inject_edge() writes kernel-format struct gpioevent_data
//   GPIO_GET_LINEHANDLE_IOCTL  output requests; the handle fd is another emulated node
//   GPIOHANDLE_SET/GET_LINE_VALUES_IOCTL on a handle
// A handle's lines stay requested until vanish() (the fake does not see a handle closed).
// A line held by someone else (hold_line) is refused with EBUSY and reported with its consumer,
// as the kernel does. vanish() removes the chip as an unplug does: open fails with ENOENT and the
// event fds hang up; reappear() brings it back. Thread-safe: umockdev runs the handler on its
// worker thread while the test thread injects edges.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace kiosk::test {

struct FakeLineRequest {
  bool requested = false;
  bool is_output = false;
  std::uint32_t handle_flags = 0;  // GPIOHANDLE_REQUEST_* as the ioctl received them
  std::uint32_t event_flags = 0;   // GPIOEVENT_REQUEST_*
  std::string consumer;
};

class FakeGpioChip {
 public:
  // Adds /dev/<devname> (sysfs class "gpio", the major:minor libgpiod checks) with `line_names`
  // (an empty name: an unnamed line). Needs the umockdev preload; check available() first.
  FakeGpioChip(std::string devname, std::string label, std::vector<std::string> line_names);
  ~FakeGpioChip();
  FakeGpioChip(const FakeGpioChip&) = delete;
  FakeGpioChip& operator=(const FakeGpioChip&) = delete;

  // True when the process runs under libumockdev-preload.so.
  static bool available();
  std::string path() const;

  // Marks a line as requested by another program (`consumer`); a request for it gets EBUSY.
  void hold_line(std::uint32_t offset, const std::string& consumer);
  // Writes a raw edge into the line's event fd: the physical level goes high (rising) or low at
  // timestamp_ns (CLOCK_MONOTONIC as the kernel stamps it). False when the line has no event fd.
  bool inject_edge(std::uint32_t offset, bool rising, std::uint64_t timestamp_ns);
  // The physical level of the line (what an output was last set to, or the input's level).
  int physical_value(std::uint32_t offset) const;
  // How often a handle set a line's value (tests see each write).
  int value_writes(std::uint32_t offset) const;
  FakeLineRequest request_of(std::uint32_t offset) const;

  void vanish();
  void reappear();

  struct State;  // public only so that the umockdev callbacks can reach it

 private:
  std::unique_ptr<State> state_;
};

}  // namespace kiosk::test
