// hal::OutputLines: the board's digital outputs (a backlight per button, the "listening" LED),
// by index in the board config's list of output lines. The state machine decides what is lit;
// a backend only drives the lines. set() never blocks and never allocates, so the tick calls it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include "core/result.hpp"

namespace kiosk::hal {

class OutputLines {
 public:
  virtual ~OutputLines() = default;
  // The lines, in index order, by name (from the board config).
  virtual std::span<const std::string> names() const = 0;
  // Drives line `line` to on (lit) or off at now_ns; a line already at that level is left
  // alone. A backend that lost its device remembers the level and applies it when the device
  // is back, and says so in the returned error only once per loss.
  virtual Status set(std::size_t line, bool on, std::int64_t now_ns) = 0;
  // The level last asked for.
  virtual bool level(std::size_t line) const = 0;
};

}  // namespace kiosk::hal
