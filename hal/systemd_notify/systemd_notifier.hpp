// hal::ServiceNotifier over systemd's notify protocol: datagrams such as "READY=1" to the
// AF_UNIX socket named by $NOTIFY_SOCKET (a path, or "@name" for the abstract namespace).
// The protocol is written out here instead of calling libsystemd's sd_notify() because that
// opens a socket and may allocate on every call, and WATCHDOG=1 is sent from inside the tick:
// this one opens the socket once at start and each message is one sendto() from a stack buffer.
// Without NOTIFY_SOCKET every call does nothing. WATCHDOG_USEC (and WATCHDOG_PID, when set,
// naming this process) give the watchdog interval.
#pragma once

#include <sys/socket.h>
#include <sys/un.h>

#include "hal/service_notifier.hpp"

namespace kiosk::hal {

class SystemdNotifier final : public ServiceNotifier {
 public:
  // Reads NOTIFY_SOCKET / WATCHDOG_USEC / WATCHDOG_PID from the environment.
  SystemdNotifier();
  ~SystemdNotifier() override;
  SystemdNotifier(const SystemdNotifier&) = delete;
  SystemdNotifier& operator=(const SystemdNotifier&) = delete;

  void ready(std::string_view status) override;
  void status(std::string_view status) override;
  void watchdog() override;
  void stopping() override;
  std::int64_t watchdog_interval_us() const override { return watchdog_us_; }
  bool connected() const { return fd_ >= 0; }

 private:
  void send(std::string_view prefix, std::string_view text);

  int fd_ = -1;
  sockaddr_un address_{};
  socklen_t address_size_ = 0;
  std::int64_t watchdog_us_ = 0;
};

}  // namespace kiosk::hal
