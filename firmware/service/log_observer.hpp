// LogObserver: the Guide's events (GuideObserver) as log events, posted from the tick to the
// EventLogger without allocating: state changes, requests heard and rejected, and each visit
// once, when it ends (destination, legs, legs explained, completed or not, its duration). Leg
// tracing is counted, never logged per tick. ObserverTee hands the Guide's events to the report
// and to this together, so the Guide keeps one observer.
#pragma once

#include <string>
#include <vector>

#include "firmware/report/guide_observer.hpp"
#include "firmware/service/event_logger.hpp"

namespace kiosk::firmware {

class LogObserver final : public GuideObserver {
 public:
  LogObserver(EventLogger& logger, double tick_period_s) : logger_(&logger), period_s_(tick_period_s) {}

  // The running content's display names (by destination index), for the lines; set at boot
  // and at a hot swap, on the tick thread. May be null.
  void set_destination_names(const std::vector<std::string>* names) { names_ = names; }

  void state_entered(std::uint64_t tick, GuideState state) override;
  void route_started(std::uint64_t tick, int destination, int legs) override;
  void leg_traced(int leg, double fingertip_mm) override;
  void route_completed() override;
  void request_decided(std::uint64_t tick, int destination, float confidence) override;

 private:
  LogEvent about(LogKind kind, std::uint64_t tick, int destination) const;
  void end_visit(std::uint64_t tick);

  EventLogger* logger_;
  double period_s_;
  const std::vector<std::string>* names_ = nullptr;
  bool in_visit_ = false;
  int destination_ = -1, legs_ = 0, legs_explained_ = 0;
  bool completed_ = false;
  std::uint64_t started_tick_ = 0;
};

class ObserverTee final : public GuideObserver {
 public:
  ObserverTee(GuideObserver& first, GuideObserver& second) : a_(&first), b_(&second) {}
  void state_entered(std::uint64_t tick, GuideState state) override {
    a_->state_entered(tick, state);
    b_->state_entered(tick, state);
  }
  void route_started(std::uint64_t tick, int destination, int legs) override {
    a_->route_started(tick, destination, legs);
    b_->route_started(tick, destination, legs);
  }
  void leg_traced(int leg, double fingertip_mm) override {
    a_->leg_traced(leg, fingertip_mm);
    b_->leg_traced(leg, fingertip_mm);
  }
  void route_completed() override {
    a_->route_completed();
    b_->route_completed();
  }
  void guide_seen(const eval::ViewTick& tick) override {
    a_->guide_seen(tick);
    b_->guide_seen(tick);
  }
  void request_decided(std::uint64_t tick, int destination, float confidence) override {
    a_->request_decided(tick, destination, confidence);
    b_->request_decided(tick, destination, confidence);
  }

 private:
  GuideObserver* a_;
  GuideObserver* b_;
};

}  // namespace kiosk::firmware
