// ReportRecorder: a GuideObserver that keeps the run report's visit, state and speech
// records. Its vectors are reserved at construction and never grow past that in a tick
// (events beyond the capacity are dropped), so observing allocates nothing.
#pragma once

#include "firmware/report/guide_observer.hpp"
#include "firmware/report/run_report.hpp"

namespace kiosk::firmware {

class ReportRecorder final : public GuideObserver {
 public:
  explicit ReportRecorder(RunReport& report);

  void state_entered(std::uint64_t tick, GuideState state) override;
  void route_started(std::uint64_t tick, int destination, int legs) override;
  void leg_traced(int leg, double fingertip_mm) override;
  void route_completed() override;
  void guide_seen(const eval::ViewTick& tick) override { report_->view.add(tick); }
  void request_decided(std::uint64_t tick, int destination, float confidence) override;

 private:
  RunReport* report_;
};

}  // namespace kiosk::firmware
