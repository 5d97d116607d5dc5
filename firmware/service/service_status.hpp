// ServiceStatus: the one composer of systemd's STATUS= line, e.g.
//   "explain Library; visitor present; content motion v3, map v5; depth sensor up; update: slot a v5 (good)"
// The loop gives it the guide's state after each tick (observe(): outside the counted tick; a
// comparison of a few values, the line built and sent only when one changed); the depth watch,
// the boot and the update agent (any thread) give it theirs. The line goes to the notifier
// only when it differs from the last one sent.
#pragma once

#include <mutex>
#include <string>

#include "firmware/guide/guide_state_machine.hpp"
#include "hal/service_notifier.hpp"

namespace kiosk::firmware {

struct GuideStatus {
  GuideState state = GuideState::kAttract;
  int destination = -1;  // being explained or confirmed, -1: none
  bool visitor_present = false;
  bool operator==(const GuideStatus&) const = default;
};

class ServiceStatus {
 public:
  explicit ServiceStatus(hal::ServiceNotifier& notifier) : notifier_(&notifier) {}

  // The tick thread, after a tick. `name` is called only when the guide's status changed.
  template <typename DestinationName>
  void observe(const GuideStatus& g, DestinationName&& name) {
    {
      std::lock_guard lock(mutex_);
      if (g == guide_) return;
      guide_ = g;
      destination_name_ = g.destination >= 0 ? std::string(name(g.destination)) : std::string();
    }
    publish();
  }
  void set_content(const std::string& versions);
  void set_depth(bool up, const std::string& why);
  void set_update(const std::string& line);  // "" when updates are off
  void start();                              // the line is sent from now on (READY carries the first)

  std::string line() const;

 private:
  std::string compose_locked() const;
  void publish();

  hal::ServiceNotifier* notifier_;
  mutable std::mutex mutex_;
  bool started_ = false;
  GuideStatus guide_;
  std::string destination_name_, content_, depth_why_, update_;
  bool depth_up_ = true;
  std::string sent_;
};

}  // namespace kiosk::firmware
