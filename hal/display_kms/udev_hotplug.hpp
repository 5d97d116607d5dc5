// DRM hotplug uevents through libudev: a monitor on the "drm" subsystem, non-blocking, that
// counts the "change" events of one card (the kernel sends HOTPLUG=1 on connector changes).
// On a box with udevd it listens to udevd's rebroadcast ("udev"); where no udevd runs
// (an initramfs, the VM test) it listens to the kernel's own uevents ("kernel").
#pragma once

#include <sys/types.h>

#include <string>

#include "core/result.hpp"

struct udev;
struct udev_monitor;

namespace kiosk::hal::kms {

class UdevHotplug {
 public:
  UdevHotplug() = default;
  UdevHotplug(const UdevHotplug&) = delete;
  UdevHotplug& operator=(const UdevHotplug&) = delete;
  ~UdevHotplug();

  // card: the device number of the DRM card to watch (st_rdev of /dev/dri/cardN).
  Status open(dev_t card);
  // The change events for the card since the last call; never blocks.
  int take_events();
  const char* source() const { return source_; }

 private:
  struct udev* udev_ = nullptr;
  struct udev_monitor* monitor_ = nullptr;
  int fd_ = -1;
  dev_t card_ = 0;
  const char* source_ = "none";
};

}  // namespace kiosk::hal::kms
