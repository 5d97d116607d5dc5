#include "firmware/report/report_recorder.hpp"

#include <algorithm>

namespace kiosk::firmware {
namespace {

template <typename T>
bool has_room(const std::vector<T>& v) {
  return v.size() < v.capacity();
}

}  // namespace

ReportRecorder::ReportRecorder(RunReport& report) : report_(&report) {
  report.states.reserve(4096);
  report.visits.reserve(1024);
  report.speech_events.reserve(1024);
}

void ReportRecorder::state_entered(std::uint64_t tick, GuideState state) {
  if (has_room(report_->states)) report_->states.push_back({tick, state});
}

void ReportRecorder::route_started(std::uint64_t tick, int destination, int legs) {
  if (has_room(report_->visits)) report_->visits.push_back({destination, legs, 0, false, tick});
}

void ReportRecorder::leg_traced(int leg, double fingertip_mm) {
  if (report_->visits.empty()) return;
  Visit& v = report_->visits.back();
  if (leg < 0 || leg >= v.legs_total) return;
  v.legs_explained = std::max(v.legs_explained, leg + 1);
  if (leg >= kMaxLegsReported) return;
  LegTrace& t = v.legs[static_cast<std::size_t>(leg)];
  ++t.trace_ticks;
  t.distance_sum_mm += fingertip_mm;
  t.distance_max_mm = std::max(t.distance_max_mm, fingertip_mm);
}

void ReportRecorder::route_completed() {
  if (!report_->visits.empty()) report_->visits.back().completed = true;
}

void ReportRecorder::request_decided(std::uint64_t tick, int destination, float confidence) {
  if (has_room(report_->speech_events)) report_->speech_events.push_back({tick, destination, confidence});
}

}  // namespace kiosk::firmware
