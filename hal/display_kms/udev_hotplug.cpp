#include "hal/display_kms/udev_hotplug.hpp"

#include <libudev.h>
#include <poll.h>
#include <unistd.h>

#include <cstring>

namespace kiosk::hal::kms {

UdevHotplug::~UdevHotplug() {
  if (monitor_ != nullptr) udev_monitor_unref(monitor_);
  if (udev_ != nullptr) udev_unref(udev_);
}

Status UdevHotplug::open(dev_t card) {
  card_ = card;
  udev_ = udev_new();
  if (udev_ == nullptr) return make_error("display kms: udev_new failed");
  // udevd's control socket says whether it runs (and rebroadcasts processed events).
  source_ = access("/run/udev/control", F_OK) == 0 ? "udev" : "kernel";
  monitor_ = udev_monitor_new_from_netlink(udev_, source_);
  if (monitor_ == nullptr) return make_error(std::string("display kms: udev monitor on \"") + source_ + "\" failed");
  if (udev_monitor_filter_add_match_subsystem_devtype(monitor_, "drm", nullptr) < 0 ||
      udev_monitor_enable_receiving(monitor_) < 0)
    return make_error("display kms: udev monitor: cannot listen to drm events");
  fd_ = udev_monitor_get_fd(monitor_);
  return {};
}

int UdevHotplug::take_events() {
  if (fd_ < 0) return 0;
  int count = 0;
  for (;;) {
    pollfd p{fd_, POLLIN, 0};
    if (poll(&p, 1, 0) <= 0 || (p.revents & POLLIN) == 0) break;
    udev_device* device = udev_monitor_receive_device(monitor_);
    if (device == nullptr) break;
    const char* action = udev_device_get_action(device);
    const bool ours = udev_device_get_devnum(device) == card_;
    if (ours && action != nullptr && std::strcmp(action, "change") == 0) ++count;
    udev_device_unref(device);
  }
  return count;
}

}  // namespace kiosk::hal::kms
