// GpioLink: how a GPIO backend's chip is doing, for logs and the appliance report.
#pragma once

#include <cstdint>
#include <string>

namespace kiosk::hal::gpio {

struct GpioLink {
  bool connected = false;
  std::uint32_t losses = 0;      // times the chip went away
  std::uint32_t reconnects = 0;  // times it came back
  std::int64_t next_retry_ns = 0;
  std::string last_error;  // why it was last lost or last failed to reopen
  // Lines whose level could not be read at open (assumed inactive until their first edge).
  std::uint32_t levels_unknown_at_open = 0;
};

}  // namespace kiosk::hal::gpio
