// GpioInputLines: hal::InputLines on a GPIO chip through libgpiod 1.6 (the kernel's v1 uAPI).
// Each line is requested for both edges with its active-low and bias flags; the kernel stamps
// every edge (CLOCK_MONOTONIC since Linux 5.7) and that stamp is the LineEvent's. poll() polls
// the event fds with a zero timeout and reads what is there into the caller's span: no
// blocking, no allocation per event.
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
  std::size_t read_ready(std::int64_t now_ns, std::span<LineEvent> out);
  std::size_t flush_pending(std::span<LineEvent> out);
  bool push_pending(const LineEvent& e);

  GpioChipConfig config_;
  std::vector<std::string> names_;
  ChipHandle chip_;
  std::vector<pollfd> fds_;           // one per line, allocated at open
  std::vector<char> active_;          // the level last reported per line
  std::vector<LineEvent> pending_;    // synthetic edges (boot levels, releases on loss), capacity 2 per line
  GpioLink link_;
};

}  // namespace kiosk::hal::gpio
