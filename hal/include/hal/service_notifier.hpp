// hal::ServiceNotifier: the systemd service-manager contract (sd_notify protocol): READY=1
// once the first frame is on screen (hal::Display::presentation_stats), WATCHDOG=1 from
// completed ticks, STATUS= lines, STOPPING=1. Without NOTIFY_SOCKET (not run by systemd)
// every call is a no-op, so the program runs alike from a shell.
#pragma once

#include <cstdint>
#include <string_view>

namespace kiosk::hal {

class ServiceNotifier {
 public:
  virtual ~ServiceNotifier() = default;
  virtual void ready(std::string_view status) = 0;
  virtual void status(std::string_view status) = 0;
  virtual void watchdog() = 0;
  virtual void stopping() = 0;
  // systemd's WatchdogSec in microseconds (WATCHDOG_USEC), 0 when the watchdog is off.
  virtual std::int64_t watchdog_interval_us() const = 0;
};

}  // namespace kiosk::hal
