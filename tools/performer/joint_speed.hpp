// Joint rotation speed of a re-read take: for every joint (end sites excluded) the angle of
// q_next · q⁻¹ between consecutive frames, the short way, times the fps, in rad/s. The root's
// local rotation is its rotation in the capture frame. A person's joints stay below about
// 10 rad/s outside ballistic throws; a frame-to-frame flip (a twist or Euler branch change)
// shows as tens of rad/s.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "skeleton/clip.hpp"

namespace kiosk::performer {

// Speed between frames f and f + 1 of joint j of clip, rad/s.
double joint_speed_rad_s(const Clip& clip, int frame, int joint);

class JointSpeedCheck {
 public:
  void add_clip(const Clip& clip);
  // {"joint_speed_p99_rad_s": {joint: v}, "joint_speed_max_rad_s": {joint: v},
  //  "joint_speed_max_overall_rad_s": v, "joint_speed_worst_at": "joint take:frame"}.
  void report(nlohmann::json& out) const;
  void set_take(const std::string& take) { take_ = take; }

 private:
  std::map<std::string, std::vector<float>> samples_;
  double max_overall_ = 0;
  std::string worst_at_, take_;
};

}  // namespace kiosk::performer
