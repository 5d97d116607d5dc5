// DepthSensorWatch: the depth sensor going away and coming back, as the report, systemd's
// STATUS= and the event log see it. The loop calls observe() once per tick (outside the
// counted part of it): it reads the backend's connected() only, allocation-free; on a change
// it fills the report's outage record (count, seconds down, the backend's last error) and says
// so, so that the caller updates STATUS= and logs it. Backends that cannot lose their sensor
// are always connected.
#pragma once

#include <string>

#include "firmware/report/depth_outages.hpp"
#include "hal/depth_source.hpp"

namespace kiosk::firmware {

class DepthSensorWatch {
 public:
  // True when the sensor was lost or came back this tick.
  bool observe(const hal::DepthSource& source, double now_s, DepthOutages& outages) {
    const bool up = source.connected();
    if (up == up_) return false;
    up_ = up;
    if (!up) {
      ++outages.count;
      down_since_s_ = now_s;
      outages.last_error = source.problem();
    } else {
      outages.total_s += now_s - down_since_s_;
    }
    outages.connected = up;
    return true;
  }
  // At the end of the run: an outage still going counts until now, with its latest reason.
  void finish(const hal::DepthSource& source, double now_s, DepthOutages& outages) const {
    if (up_) return;
    outages.total_s += now_s - down_since_s_;
    if (std::string why = source.problem(); !why.empty()) outages.last_error = std::move(why);
  }
  bool down() const { return !up_; }

 private:
  bool up_ = true;
  double down_since_s_ = 0;
};

// A status line while the sensor is down; `otherwise` (the usual line) once it is back. The
// appliance's STATUS= itself is composed by service/service_status.hpp (ServiceStatus::set_depth).
inline std::string depth_status_line(const DepthSensorWatch& watch, const DepthOutages& outages,
                                     const std::string& otherwise) {
  if (!watch.down()) return otherwise;
  return "depth sensor: lost" + (outages.last_error.empty() ? std::string() : " (" + outages.last_error + ")") +
         "; guide on buttons only";
}

}  // namespace kiosk::firmware
