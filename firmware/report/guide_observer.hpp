// GuideObserver: what happens in a visit, as events, for whoever keeps count (the run report,
// later a journal). The Guide calls these on the tick thread: an observer must not block or
// allocate in them.
#pragma once

#include <cstdint>

#include "eval/player_view.hpp"
#include "firmware/guide/guide_state_machine.hpp"

namespace kiosk::firmware {

class GuideObserver {
 public:
  virtual ~GuideObserver() = default;
  virtual void state_entered(std::uint64_t tick, GuideState state) = 0;
  virtual void route_started(std::uint64_t tick, int destination, int legs) = 0;
  // A tick of tracing `leg` with the fingertip this far from it.
  virtual void leg_traced(int leg, double fingertip_mm) = 0;
  virtual void route_completed() = 0;
  // A tick on which the guide explained, talked to the visitor or greeted, as they saw it.
  virtual void guide_seen(const eval::ViewTick& /*tick*/) {}
  // A request heard (destination) or rejected (-1).
  virtual void request_decided(std::uint64_t tick, int destination, float confidence) = 0;
};

}  // namespace kiosk::firmware
