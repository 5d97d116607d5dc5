// The depth sensor's outages over a run (a backend that can lose it: the Kinect v2 unplugged,
// its cable, its power): how many, how long in all, why the last one. Part of the run report
// (run_report.hpp), filled by DepthSensorWatch (depth_sensor_watch.hpp).
#pragma once

#include <cstdint>
#include <string>

namespace kiosk::firmware {

struct DepthOutages {
  std::uint64_t count = 0;
  double total_s = 0;
  std::string last_error;
  bool connected = true;  // at the end of the run
};

}  // namespace kiosk::firmware
