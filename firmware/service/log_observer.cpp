#include "firmware/service/log_observer.hpp"

#include <algorithm>

namespace kiosk::firmware {

LogEvent LogObserver::about(LogKind kind, std::uint64_t tick, int destination) const {
  LogEvent e;
  e.kind = kind;
  e.tick = tick;
  e.a = destination;
  if (names_ && destination >= 0 && static_cast<std::size_t>(destination) < names_->size())
    e.set_text((*names_)[static_cast<std::size_t>(destination)]);  // a copy into the record: no allocation
  return e;
}

void LogObserver::end_visit(std::uint64_t tick) {
  if (!in_visit_) return;
  in_visit_ = false;
  LogEvent e = about(LogKind::kVisitEnded, tick, destination_);
  e.b = legs_;
  e.c = legs_explained_;
  e.flag = completed_;
  e.value = static_cast<double>(tick - started_tick_) * period_s_;
  logger_->post(e);
}

void LogObserver::state_entered(std::uint64_t tick, GuideState state) {
  if (state != GuideState::kExplain) end_visit(tick);  // done, or left, or a new choice
  LogEvent e = about(LogKind::kStateEntered, tick, -1);
  e.a = static_cast<std::int64_t>(state);
  logger_->post(e);
}

void LogObserver::route_started(std::uint64_t tick, int destination, int legs) {
  end_visit(tick);  // a new route straight from an explanation
  in_visit_ = true;
  destination_ = destination;
  legs_ = legs;
  legs_explained_ = 0;
  completed_ = false;
  started_tick_ = tick;
  LogEvent e = about(LogKind::kVisitStarted, tick, destination);
  e.b = legs;
  logger_->post(e);
}

void LogObserver::leg_traced(int leg, double) {
  if (in_visit_ && leg >= 0 && leg < legs_) legs_explained_ = std::max(legs_explained_, leg + 1);
}

void LogObserver::route_completed() {
  if (in_visit_) completed_ = true;
}

void LogObserver::request_decided(std::uint64_t tick, int destination, float confidence) {
  LogEvent e = about(destination >= 0 ? LogKind::kRequestHeard : LogKind::kRequestRejected, tick, destination);
  e.value = confidence;
  logger_->post(e);
}

}  // namespace kiosk::firmware
