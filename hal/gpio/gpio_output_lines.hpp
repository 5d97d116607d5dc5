// GpioOutputLines: hal::OutputLines on a GPIO chip through libgpiod 1.6 (backlights, the
// "listening" LED). Lines are requested as outputs at open, all off (active-low applied by the
// kernel); set() writes a line only when its level changes. A chip that goes away is reported
// once (the error of that set()) and in link(); the levels asked for meanwhile are kept and
// written when a later set() finds the chip back (reopened at most every retry_interval_ns).
#pragma once

#include <gpiod.h>

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "hal/gpio/gpio_chip.hpp"
#include "hal/gpio/gpio_config.hpp"
#include "hal/gpio/gpio_link.hpp"
#include "hal/output_lines.hpp"

namespace kiosk::hal::gpio {

class GpioOutputLines final : public OutputLines {
 public:
  static Result<std::unique_ptr<GpioOutputLines>> open(GpioChipConfig config);

  std::span<const std::string> names() const override { return names_; }
  Status set(std::size_t line, bool on, std::int64_t now_ns) override;
  bool level(std::size_t line) const override { return line < wanted_.size() && wanted_[line]; }

  const GpioLink& link() const { return link_; }

 private:
  explicit GpioOutputLines(GpioChipConfig config);
  Status connect();
  Status lose(std::int64_t now_ns, const std::string& why);

  GpioChipConfig config_;
  std::vector<std::string> names_;
  ChipHandle chip_;
  std::vector<gpiod_line*> lines_;
  std::vector<bool> wanted_;   // the level asked for
  std::vector<bool> written_;  // the level on the line
  GpioLink link_;
};

}  // namespace kiosk::hal::gpio
