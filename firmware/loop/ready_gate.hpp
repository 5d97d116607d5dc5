// READY=1 to the service manager once a frame is really on screen, as the display says
// (hal::Display::presentation_stats(): on KMS the first completed flip, offscreen the first
// finished frame), not merely once the first frame was drawn: a projector unplugged at boot
// or a DRM master held by another process holds READY back until the guide is on the wall.
// The loop polls it after each tick until it is ready; it knows no backend.
#pragma once

#include <string_view>

#include "hal/display.hpp"
#include "hal/service_notifier.hpp"

namespace kiosk::firmware {

class ReadyGate {
 public:
  // True once READY=1 was sent, by this call or an earlier one.
  bool poll(const hal::Display& display, hal::ServiceNotifier& notifier, std::string_view status) {
    if (ready_) return true;
    if (display.presentation_stats().first_shown_ns < 0) return false;
    notifier.ready(status);
    ready_ = true;
    return true;
  }
  bool ready() const { return ready_; }

 private:
  bool ready_ = false;
};

}  // namespace kiosk::firmware
