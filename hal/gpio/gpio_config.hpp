// What hal/gpio opens: one GPIO chip and the lines on it, as a board config names them.
// Plain data; firmware fills it from board.toml (keys in README.md).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace kiosk::hal::gpio {

// The line's pull resistor. as_is: leave what the kernel / device tree set (old kernels offer
// nothing else).
enum class Bias { as_is, disable, pull_up, pull_down };

struct GpioLineConfig {
  std::string key;                      // the board's name for the line: "select", "presence", "led:listening"
  std::optional<std::uint32_t> offset;  // the line's offset on the chip, or
  std::string name;                     // its name on the chip ("BTN_SELECT"); exactly one of the two
  bool active_low = false;              // pressed / lit / present = electrically low
  Bias bias = Bias::as_is;              // inputs only
};

struct GpioChipConfig {
  std::string config_key = "input";      // prefix of every error ("input.chip: ...")
  std::string chip;                      // a path ("/dev/gpiochip0"), a /dev name ("gpiochip0") or the chip's label
  std::string consumer = "guide-kiosk";  // shown to other programs (gpioinfo) as the holder
  std::vector<GpioLineConfig> lines;     // in board order: index i is LineEvent::line == i
  std::int64_t retry_interval_ns = 1'000'000'000;  // a lost chip is reopened this often
};

}  // namespace kiosk::hal::gpio
