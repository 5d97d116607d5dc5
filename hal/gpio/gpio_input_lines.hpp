// GpioInputLines: hal::InputLines on a GPIO chip through libgpiod 1.6 (the kernel's v1 uAPI).
// Each line is requested for both edges with its active-low and bias flags; the kernel stamps
// every edge (CLOCK_MONOTONIC since Linux 5.7) and that stamp is the LineEvent's. poll() polls
// the event fds with a zero timeout, reads what is there into a buffer made at open, and hands
// out the edges stamped up to now_ns in time order (the rest, and what does not fit the
// caller's span, stays for the next call): no blocking, no allocation per event.
//
// A chip that goes away (an unplugged GPIO expander: the fds hang up or read ENODEV) is
// reported in link(), every line that was active gets a release edge (a held button must not
// stick), and the chip is reopened every retry_interval_ns from poll() until it is back; the
// guide carries on without buttons meanwhile.
#pragma once

#include <poll.h>

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "hal/gpio/gpio_chip.hpp"
#include "hal/gpio/gpio_config.hpp"
#include "hal/gpio/gpio_link.hpp"
#include "hal/input_lines.hpp"

namespace kiosk::hal::gpio {

class GpioInputLines final : public InputLines {
 public:
  // Opens the chip and requests every line; a missing chip, line or a busy line is an error
  // naming the config key, the chip and the holder. `now_ns`: the monotonic time of the open,
  // the timestamp of the edges that report lines already active at boot.
  static Result<std::unique_ptr<GpioInputLines>> open(GpioChipConfig config, std::int64_t now_ns);

  std::span<const std::string> names() const override { return names_; }
  Result<std::size_t> poll(std::int64_t now_ns, std::span<LineEvent> out) override;

  const GpioLink& link() const { return link_; }

 private:
  explicit GpioInputLines(GpioChipConfig config);
  Status connect(std::int64_t now_ns);
  void lose(std::int64_t now_ns, const std::string& why);
  void read_ready(std::int64_t now_ns);
  void hold(const LineEvent& e);
  std::size_t hand_out(std::int64_t now_ns, std::span<LineEvent> out);

  GpioChipConfig config_;
  std::vector<std::string> names_;
  ChipHandle chip_;
  std::vector<pollfd> fds_;      // one per line, allocated at open
  std::vector<char> active_;     // the level after the last edge read per line
  std::vector<LineEvent> held_;  // edges read and not handed out yet, in time order
  GpioLink link_;
};

}  // namespace kiosk::hal::gpio
