// Where the guide looks: a sequence of gaze shifts, each from where the previous one ended to
// a point (on the board or in the room) or the visitor's face. A shift moves the head yaw and
// pitch (in a body frame: x left, y up, z forward) along a minimum-jerk profile. Moving
// angles, not points or world directions, turns the head through the front as a person does:
// a straight line between two points can pass through the head (a far point in the room, then
// the board), and a world slerp between the board and a visitor almost opposite goes round
// the back or an arbitrary way. Shifts never overlap: one starts when the last has ended.
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <vector>

#include "performer/timing.hpp"

namespace kiosk::performer {

struct GazeAngles {
  double yaw = 0;    // + to the left
  double pitch = 0;  // + down
};

// Angles toward `d` (body frame). Beyond 140° to the side the yaw folds back to 0 at straight
// behind, so a target passing behind the guide never makes the yaw jump from +π to −π.
inline GazeAngles angles_toward(const Eigen::Vector3d& d) {
  const double yaw = std::atan2(d.x(), d.z());
  constexpr double kFold = 140.0 * M_PI / 180;
  GazeAngles a;
  a.yaw = std::abs(yaw) <= kFold ? yaw : std::copysign(kFold * (M_PI - std::abs(yaw)) / (M_PI - kFold), yaw);
  a.pitch = std::atan2(-d.y(), std::hypot(d.x(), d.z()));
  return a;
}

inline double turn_between(const GazeAngles& a, const GazeAngles& b) {
  return std::hypot(a.yaw - b.yaw, a.pitch - b.pitch);
}

// The body frame of a stance yaw (facing (sin yaw, 0, cos yaw)).
inline Eigen::Quaterniond body_frame(double yaw) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY()));
}

struct GazeTarget {
  Eigen::Vector3d point{0.6, 1.35, 0};  // world, used when !visitor
  bool visitor = false;                 // the visitor's face
};

// Where the eyes are, the body frame, and the visitor's face at one instant.
struct GazeView {
  Eigen::Vector3d eye;
  Eigen::Quaterniond body;  // body → world
  Eigen::Vector3d face;
  GazeAngles toward(const GazeTarget& g) const {
    return angles_toward(body.conjugate() * ((g.visitor ? face : g.point) - eye));
  }
};

class GazePlan {
 public:
  // A shift to `to` over [start, end] (start no earlier than the end of the last shift).
  void shift(double start, double end, const GazeTarget& to) {
    start = std::max(start, busy_until());
    shifts_.push_back({start, std::max(end, start), to});
  }
  double busy_until() const { return shifts_.empty() ? 0.0 : shifts_.back().end; }
  // Where the last shift goes (the target the script plans from).
  const GazeTarget& last_target() const { return shifts_.empty() ? initial_ : shifts_.back().to; }

  GazeAngles angles(double t, const GazeView& view) const {
    const int k = current(t);
    if (k < 0) return view.toward(initial_);
    const GazeAngles a = view.toward(k == 0 ? initial_ : shifts_[k - 1].to), b = view.toward(shifts_[k].to);
    const double s = progress(k, t);
    return {a.yaw + (b.yaw - a.yaw) * s, a.pitch + (b.pitch - a.pitch) * s};
  }
  // 1 while looking at the visitor, 0 elsewhere, minimum jerk in between (opens the torso).
  double visitor_weight(double t) const {
    const int k = current(t);
    if (k < 0) return initial_.visitor ? 1.0 : 0.0;
    const double a = (k == 0 ? initial_ : shifts_[k - 1].to).visitor ? 1.0 : 0.0;
    const double b = shifts_[k].to.visitor ? 1.0 : 0.0;
    return a + (b - a) * progress(k, t);
  }

 private:
  struct Shift {
    double start, end;
    GazeTarget to;
  };
  int current(double t) const {  // the last shift started at or before t, −1 when none
    auto it = std::upper_bound(shifts_.begin(), shifts_.end(), t, [](double x, const Shift& s) { return x < s.start; });
    return static_cast<int>(it - shifts_.begin()) - 1;
  }
  double progress(int k, double t) const {
    const Shift& s = shifts_[k];
    return s.end > s.start ? minimum_jerk((t - s.start) / (s.end - s.start)) : 1.0;
  }
  GazeTarget initial_;
  std::vector<Shift> shifts_;
};

}  // namespace kiosk::performer
