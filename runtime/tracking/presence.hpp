// Presence with hysteresis: seen for on_s without a gap makes present, unseen for off_s makes
// absent; a glimpse shorter than on_s and an occlusion shorter than off_s change nothing.
#pragma once

#include <cstdint>

namespace kiosk::tracking {

class PresenceHysteresis {
 public:
  PresenceHysteresis(double on_s, double off_s)
      : on_ns_(static_cast<std::int64_t>(on_s * 1e9)), off_ns_(static_cast<std::int64_t>(off_s * 1e9)) {}

  bool present() const { return present_; }

  bool update(bool seen, std::int64_t now_ns) {
    if (seen != last_seen_ || !started_) {
      since_ns_ = now_ns;
      last_seen_ = seen;
      started_ = true;
    }
    const std::int64_t held_ns = now_ns - since_ns_;
    if (seen && !present_ && held_ns >= on_ns_) present_ = true;
    if (!seen && present_ && held_ns >= off_ns_) present_ = false;
    return present_;
  }

 private:
  std::int64_t on_ns_, off_ns_;
  std::int64_t since_ns_ = 0;
  bool last_seen_ = false, started_ = false, present_ = false;
};

}  // namespace kiosk::tracking
