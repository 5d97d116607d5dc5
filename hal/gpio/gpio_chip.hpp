// The boot-time half of hal/gpio over libgpiod 1.6: open a chip by path, name or label, find
// each configured line, request it, and say exactly what went wrong (the config key, the chip,
// the consumer holding a busy line). Shared by the input and the output lines.
#pragma once

#include <gpiod.h>

#include <memory>
#include <string>
#include <vector>

#include "core/result.hpp"
#include "hal/gpio/gpio_config.hpp"

namespace kiosk::hal::gpio {

struct ChipCloser {
  void operator()(gpiod_chip* chip) const { gpiod_chip_close(chip); }
};
using ChipHandle = std::unique_ptr<gpiod_chip, ChipCloser>;

// "gpiochip0 [pinctrl-bcm2711]"
std::string describe_chip(gpiod_chip* chip);

// Opens config.chip: a path when it starts with '/', else a /dev name, else a label.
Result<ChipHandle> open_chip(const GpioChipConfig& config);

// How a line is requested.
enum class Direction { input_both_edges, output };

// Finds and requests every line of `config` on `chip`, in order; on failure releases what it
// requested (closing the chip does) and names the line's key, the chip and, for a busy line,
// its consumer. `initial_outputs` (outputs only) are the logical levels to start from.
Result<std::vector<gpiod_line*>> request_lines(gpiod_chip* chip, const GpioChipConfig& config, Direction direction,
                                               const std::vector<bool>& initial_outputs = {});

// Checks a config before anything is opened: a chip named, lines with exactly one of offset /
// name, keys unique and not empty.
Status validate(const GpioChipConfig& config);

}  // namespace kiosk::hal::gpio
