#include "hal/systemd_notify/systemd_notifier.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <string>

namespace kiosk::hal {
namespace {

std::int64_t watchdog_from_environment() {
  const char* usec = std::getenv("WATCHDOG_USEC");
  if (!usec) return 0;
  if (const char* pid = std::getenv("WATCHDOG_PID"); pid && std::strtol(pid, nullptr, 10) != getpid()) return 0;
  long long value = std::strtoll(usec, nullptr, 10);
  return value > 0 ? value : 0;
}

}  // namespace

SystemdNotifier::SystemdNotifier() : watchdog_us_(watchdog_from_environment()) {
  const char* name = std::getenv("NOTIFY_SOCKET");
  if (!name || (name[0] != '/' && name[0] != '@')) return;
  std::size_t length = std::strlen(name);
  if (length >= sizeof(address_.sun_path)) return;
  address_.sun_family = AF_UNIX;
  std::memcpy(address_.sun_path, name, length);
  if (name[0] == '@') address_.sun_path[0] = '\0';  // abstract namespace
  address_size_ = static_cast<socklen_t>(offsetof(sockaddr_un, sun_path) + length + (name[0] == '/' ? 1 : 0));
  fd_ = socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
}

SystemdNotifier::~SystemdNotifier() {
  if (fd_ >= 0) close(fd_);
}

// One datagram "prefix + text" from a stack buffer (no allocation); text is cut to fit.
void SystemdNotifier::send(std::string_view prefix, std::string_view text) {
  if (fd_ < 0) return;
  char buffer[512];
  // An empty string_view's data() may be null, and memcpy from null is undefined even for 0 bytes.
  std::size_t n = std::min(prefix.size(), sizeof buffer);
  if (n > 0) std::memcpy(buffer, prefix.data(), n);
  std::size_t m = std::min(text.size(), sizeof buffer - n);
  if (m > 0) std::memcpy(buffer + n, text.data(), m);
  sendto(fd_, buffer, n + m, MSG_NOSIGNAL | MSG_DONTWAIT, reinterpret_cast<const sockaddr*>(&address_), address_size_);
}

void SystemdNotifier::ready(std::string_view status) { send("READY=1\nSTATUS=", status); }
void SystemdNotifier::status(std::string_view status) { send("STATUS=", status); }
void SystemdNotifier::watchdog() { send("WATCHDOG=1", {}); }
void SystemdNotifier::stopping() { send("STOPPING=1", {}); }

}  // namespace kiosk::hal
