// Session script per take. All times in seconds from the start of the take, positions in the
// world frame. Durations follow human-motion.md: Fitts' law for reaches, 0.1–0.3 m/s tracing,
// pauses at turns, gaze alternating between the map and the listener.
#include "performer/script.hpp"

#include <algorithm>

#include "performer/gaze.hpp"
#include "performer/stepping.hpp"

namespace kiosk::performer {
namespace {

constexpr double kStepReachFraction = 0.85;  // step when beyond 85 % of comfortable reach
constexpr double kTargetWidthM = 0.03;       // a route node is a few cm wide

class Planner {
 public:
  Planner(const Body& body, const BoardGeometry& board, const TakeRequest& req, TakePlan& plan)
      : body_(body), board_(board), req_(req), plan_(plan), rng_(req.seed) {}

  void run();

 private:
  // State bookkeeping.
  void begin_state(const char* label) {
    if (!plan_.states.empty()) plan_.states.back().end_s = t_;
    plan_.states.push_back({t_, t_, label});
  }

  double open_angle() const {
    // Turned 32–39° to the room (was 11–31°), a little more when the visitor stands to the
    // right; the trunk's twist turns the chest farther to the listener. Opened 40–50°, the
    // reaches from beside the board turned the shoulder and wrist faster than a person's
    // (up to 19 rad/s at some performer seeds).
    const Vec3 v = plan_.visitor_root.at(t_);
    return std::clamp(0.45 + 0.15 * (v.x() - 0.6), 0.55, 0.9) + style_open_;
  }

  Vec3 on_board(double u, double v) const { return board_.to_world(u, v, rng_contact_offset_); }

  // Gaze: every shift goes through shift_gaze (human head timing, one shift at a time).
  double shift_gaze(double t0, const GazeTarget& to, double min_duration_s = 0);
  void look_at(const Vec3& p, double lead_s = 0.25) { shift_gaze(t_ - lead_s, {p, false}); }
  double look_at_visitor(double t0) { return shift_gaze(t0, {gaze_point_, true}); }
  void glance_visitor(double hold_s) {
    const double there = look_at_visitor(t_);
    t_ = std::max(t_ + hold_s, there);
    shift_gaze(t_, {gaze_point_, false});
    t_ += 0.3;  // the hand may move again while the head is still turning back
  }
  Vec3 eye_at() const { return stance_.centre + Vec3(0, 0.936 * body_.height_m, 0); }  // Drillis & Contini
  void hold(double s) { t_ += s; }

  // Arm.
  void end_contact() {
    if (in_contact_) plan_.contacts.push_back({contact_start_, t_, "touch"});
    in_contact_ = false;
  }
  void begin_contact() {
    in_contact_ = true;
    contact_start_ = t_;
  }
  void retract() {
    if (arm_out_ == 0) return;
    end_contact();
    const double dur = rng_.uniform(0.55, 0.8);
    plan_.arm_blend.move(t_, t_ + dur, 0.0);
    plan_.pointing.move(t_ + 0.2, t_ + dur, 0.0);
    plan_.on_board.move(t_, t_ + dur * 0.5, 0.0);
    t_ += dur * 0.8;
    arm_out_ = 0;
  }
  void reach(const Vec3& q, bool board_point);
  void trace(const Vec3& q);
  void go_to_point(const Vec3& q, const std::vector<Vec3>& also);
  void step_if_needed(const std::vector<Vec3>& points);

  // States.
  void idle(double dur);
  void greet();
  void bow(double start, double down_s, double up_start, double up_s, double depth_rad, double nod_rad);
  void listen(double dur);
  void explain(double dur);
  void point_space();
  void farewell();
  void place_visitor();
  std::vector<Vec3> make_route();

  const Body& body_;
  const BoardGeometry& board_;
  const TakeRequest& req_;
  TakePlan& plan_;
  Rng rng_;
  double t_ = 0;
  Stance stance_;
  int arm_out_ = 0;       // 0 at rest, 1 on the board or pointing
  Vec3 arm_at_{0, 0, 0};  // where the fingertip target is when out
  bool in_contact_ = false;
  double contact_start_ = 0;
  double rng_contact_offset_ = 0.004;
  double style_open_ = 0;
  Vec3 gaze_point_{0.6, 1.35, 0};  // the last point (not the visitor) the gaze went to
};

// Starts at t0, or when the shift under way ends, and lasts gaze_shift_s of the turn (at
// least min_duration_s). Returns the arrival time.
double Planner::shift_gaze(double t0, const GazeTarget& to, double min_duration_s) {
  const double start = std::max(t0, plan_.gaze.busy_until());
  const GazeView view{eye_at(), body_frame(stance_.yaw), plan_.visitor_face(start)};
  const double turn = turn_between(plan_.gaze.angles(start, view), view.toward(to));
  const double end = start + std::max(gaze_shift_s(turn), min_duration_s);
  plan_.gaze.shift(start, end, to);
  if (!to.visitor) gaze_point_ = to.point;
  return end;
}

void Planner::step_if_needed(const std::vector<Vec3>& points) {
  if (stance_reaches(body_, stance_, points, kStepReachFraction)) return;
  Vec3 mid = Vec3::Zero();
  for (const Vec3& p : points) mid += p;
  mid /= double(points.size());
  Stance next = stance_for(body_, points, open_angle());
  retract();
  look_at(mid, 0.1);
  t_ = plan_steps(body_, stance_, next, t_, rng_, plan_) - rng_.uniform(0.2, 0.35);  // reach overlaps landing
  stance_ = next;
}

void Planner::reach(const Vec3& q, bool board_point) {
  const Vec3 shoulder = right_shoulder_at(body_, stance_);
  const Vec3 from = arm_out_ ? arm_at_ : shoulder + Vec3(0, -0.55, 0);
  // From rest the hand swings on an arc about the shoulder (pose.cpp): Fitts' distance is the
  // arc's length, not the chord's.
  const Vec3 a = from - shoulder, b = q - shoulder;
  const double dist =
      arm_out_ ? (q - from).norm() : std::atan2(a.cross(b).norm(), a.dot(b)) * 0.5 * (a.norm() + b.norm());
  const double dur = fitts_duration_s(dist, kTargetWidthM, rng_.uniform(0.12, 0.18), rng_.uniform(0.10, 0.14));
  if (board_point && (q - shoulder).norm() > body_.comfortable_reach_m()) ++plan_.far_reaches;  // stretched
  look_at(q);
  if (arm_out_) {
    // From one board point to another: lift off, arc, land again.
    end_contact();
    const double mid = t_ + dur * 0.45;
    plan_.lift_m.move(t_, mid, 0.03 + 0.08 * std::min(dist, 0.6));
    plan_.lift_m.move(mid, t_ + dur, 0.0);
    plan_.arm_target.move(t_, t_ + dur, q, Profile::kReach);
  } else {
    // The target may only jump while the arm is fully at rest: a retract overlapping the
    // next action still has some blend left, and a jump then moves the hand in one frame.
    t_ = std::max(t_, plan_.arm_blend.last_time());
    plan_.arm_target.set(t_, q);
    plan_.arm_blend.move(t_, t_ + dur, 1.0, Profile::kReach);
    plan_.pointing.move(t_, t_ + dur * 0.7, 1.0);
  }
  plan_.on_board.move(t_ + dur * 0.3, t_ + dur, board_point ? 1.0 : 0.0);
  t_ += dur;
  arm_out_ = 1;
  arm_at_ = q;
  if (board_point) begin_contact();
}

void Planner::trace(const Vec3& q) {
  const double len = (q - arm_at_).norm();
  const double speed = rng_.uniform(0.10, 0.25);  // m/s along the line
  const double dur = std::max(0.5, len / speed);
  // The fingertip stays on the board, rising and settling a few mm as a finger does.
  Vec3 target = q;
  target.z() = board_.to_world(0, 0, rng_.uniform(0.002, 0.008)).z();
  plan_.arm_target.move(t_, t_ + dur, target);
  // The eyes follow the finger along the leg (slowly: the leg is 0.1–0.3 m long).
  shift_gaze(t_, {q, false}, dur * 0.8);
  t_ += dur;
  arm_at_ = target;
}

void Planner::go_to_point(const Vec3& q, const std::vector<Vec3>& also) {
  std::vector<Vec3> pts = also;
  pts.push_back(q);
  const bool stepped_before = !stance_reaches(body_, stance_, pts, kStepReachFraction);
  const Vec3 shoulder_before = right_shoulder_at(body_, stance_);
  step_if_needed(pts);
  if (stepped_before && (q - shoulder_before).norm() > body_.comfortable_reach_m()) ++plan_.far_reaches_with_step;
  reach(q, true);
}

std::vector<Vec3> Planner::make_route() {
  // A walking route drawn on the map: axis-aligned legs (paths) with the odd diagonal, from
  // one side of the board toward the other, kept inside the comfortably reachable band.
  const bool left_to_right = rng_.chance(0.5);
  double u = left_to_right ? rng_.uniform(0.08, 0.35) : rng_.uniform(0.85, 1.12);
  double v = rng_.uniform(0.2, 0.7);
  std::vector<Vec3> pts{on_board(u, v)};
  const int legs = rng_.integer(5, 8);
  for (int i = 0; i < legs; ++i) {
    const bool horizontal = (i % 2 == 0) || rng_.chance(0.2);
    double du = 0, dv = 0;
    if (horizontal) du = (left_to_right ? 1 : -1) * rng_.uniform(0.12, 0.26);
    else dv = (rng_.chance(0.5) ? 1 : -1) * rng_.uniform(0.10, 0.24);
    if (rng_.chance(0.2)) dv += rng_.uniform(-0.1, 0.1);  // diagonal
    u = std::clamp(u + du, 0.06, 1.14);
    v = std::clamp(v + dv, 0.16, 0.74);
    if (std::abs(u - pts.back().x()) + std::abs(board_.to_world(u, v).y() - pts.back().y()) < 0.08) continue;
    pts.push_back(on_board(u, v));
  }
  return pts;
}

void Planner::explain(double dur) {
  begin_state("explain");
  const double end = t_ + dur;
  const std::vector<Vec3> route = make_route();
  // "You are here."
  go_to_point(route[0], {});
  hold(rng_.uniform(0.7, 1.1));
  glance_visitor(rng_.uniform(0.6, 1.0));
  std::size_t i = 1;
  for (; i < route.size() && end - t_ > 11.0; ++i) {
    const Vec3 a = route[i - 1], b = route[i];
    if (!stance_reaches(body_, stance_, {a, b}, kStepReachFraction)) {
      // Lift the finger, step so the whole leg is in reach, put the finger back on the leg.
      go_to_point(a, {b});
      hold(rng_.uniform(0.2, 0.4));
    }
    trace(b);
    hold(rng_.uniform(0.3, 0.6));  // pause at the turn / landmark
    const double r = rng_.uniform();
    if (r < 0.45) {
      glance_visitor(rng_.uniform(0.5, 1.1));
    } else if (r < 0.65) {
      // Lift the hand, talk to the visitor, come back to the map.
      retract();
      plan_.left_gesture.move(t_, t_ + 0.5, rng_.uniform(0.4, 0.8));
      glance_visitor(rng_.uniform(0.8, 1.4));
      plan_.left_gesture.move(t_, t_ + 0.5, 0.0);
      go_to_point(b, {route[std::min(i + 1, route.size() - 1)]});
      hold(0.2);
    }
  }
  // The destination: hold on it, tell the visitor.
  hold(rng_.uniform(0.6, 1.0));
  glance_visitor(rng_.uniform(0.8, 1.2));
  const Vec3 destination = route[i - 1];
  // Recap while time remains: "from here ... to there", jumping between far points.
  int recap = 0;
  while (end - t_ > 4.5) {
    const Vec3 q = (recap % 2 == 0) ? route[0] : destination;
    go_to_point(q, {});
    hold(rng_.uniform(0.6, 1.0));
    glance_visitor(rng_.uniform(0.5, 0.9));
    ++recap;
  }
  retract();
  look_at_visitor(t_);
  if (end - t_ > 1.2) {
    plan_.nod_rad.move(t_ + 0.3, t_ + 0.6, 0.12);
    plan_.nod_rad.move(t_ + 0.6, t_ + 1.0, 0.0);
  }
  t_ = std::max(t_, end);
}

void Planner::idle(double dur) {
  begin_state("idle");
  const double end = t_ + dur;
  while (end - t_ > 0.8) {
    look_at(board_.to_world(rng_.uniform(0.2, 1.0), rng_.uniform(0.2, 0.7)), 0.0);
    hold(std::min(end - t_, rng_.uniform(0.8, 1.6)));
  }
  t_ = end;
}

// A bow with a nod: down from `start` over down_s, back up from up_start over up_s.
void Planner::bow(double start, double down_s, double up_start, double up_s, double depth_rad, double nod_rad) {
  plan_.bow_rad.move(start, start + down_s, depth_rad);
  plan_.nod_rad.move(start, start + down_s, nod_rad);
  plan_.bow_rad.move(up_start, up_start + up_s, 0.0);
  plan_.nod_rad.move(up_start, up_start + up_s, 0.0);
}

void Planner::greet() {
  begin_state("greet");
  look_at_visitor(t_);
  bow(t_ + 0.3, 0.6, t_ + 1.1, 0.7, rng_.uniform(0.15, 0.25), 0.2);
  const double offered = t_ + 2.1;
  plan_.left_gesture.move(t_ + 1.6, offered, rng_.uniform(0.5, 0.9));
  t_ += rng_.uniform(2.2, 2.8);
  // The hand comes down over 0.4 s, never sooner than it went up (a shorter greet would have
  // dropped it in a tenth of a second).
  const double lowered = std::max(t_ - 0.4, offered);
  plan_.left_gesture.move(lowered, lowered + 0.4, 0.0);
  t_ = lowered + 0.4;
}

void Planner::listen(double dur) {
  begin_state("listen");
  look_at_visitor(t_);
  const double end = t_ + dur;
  double t = t_ + rng_.uniform(0.5, 0.9);
  while (t + 0.8 < end) {  // listener nods
    plan_.nod_rad.move(t, t + 0.3, rng_.uniform(0.08, 0.15));
    plan_.nod_rad.move(t + 0.3, t + 0.7, 0.0);
    t += rng_.uniform(1.0, 1.8);
  }
  t_ = end;
}

void Planner::point_space() {
  begin_state("point-space");
  // Point into the room: toward where the destination lies beyond the map (a door, a corridor).
  const Vec3 shoulder = right_shoulder_at(body_, stance_);
  const double yaw = stance_.yaw + rng_.uniform(0.35, 0.9);  // ahead and into the room
  const double up = rng_.uniform(0.0, 0.25);
  const Vec3 dir = Vec3(std::sin(yaw) * std::cos(up), std::sin(up), std::cos(yaw) * std::cos(up));
  const Vec3 far_point = shoulder + dir * rng_.uniform(3.0, 6.0);
  const Vec3 tip = shoulder + dir * (0.9 * body_.full_reach_m());
  reach(tip, false);
  hold(rng_.uniform(0.4, 0.7));
  look_at(far_point, 0.0);
  hold(rng_.uniform(0.4, 0.6));
  glance_visitor(rng_.uniform(0.6, 0.9));
  retract();
  hold(0.3);
}

void Planner::farewell() {
  begin_state("farewell");
  look_at_visitor(t_);
  bow(t_ + 0.4, 0.7, t_ + 1.3, 0.7, rng_.uniform(0.2, 0.3), 0.15);
  t_ += rng_.uniform(2.2, 2.7);
}

void Planner::place_visitor() {
  // Left, centre or right of the board (cycled through the session, jittered), 0.8–2.5 m out.
  static const double kSideX[3] = {-0.35, 0.6, 1.55};
  const int side = (req_.index + int(req_.seed % 3)) % 3;
  Vec3 stand(kSideX[side] + rng_.uniform(-0.25, 0.25), 0.95, rng_.uniform(0.9, 2.5));
  if (std::abs(stand.x() - 0.6) < 0.5) stand.z() = std::max(stand.z(), 1.3);  // not between guide and map
  // The visitor walks in during the first seconds of the take.
  const Vec3 arrive_from = stand + Vec3(rng_.uniform(-0.6, 0.6), 0, 1.2);
  plan_.visitor_root.set(0, arrive_from);
  plan_.visitor_root.move(0.2, rng_.uniform(1.6, 2.4), stand);
}

void Planner::run() {
  place_visitor();
  style_open_ = rng_.uniform(-0.05, 0.05);
  rng_contact_offset_ = rng_.uniform(0.002, 0.006);
  plan_.sway_phase = rng_.uniform(0, 2 * M_PI);
  plan_.breath_period_s = 60.0 / rng_.uniform(12, 18);  // 12–20 breaths a minute
  plan_.elbow_swivel = rng_.uniform(0.35, 0.7);
  // Start standing by the board, right of its centre.
  stance_ = stance_for(body_, {board_.to_world(rng_.uniform(0.5, 0.8), 0.45)}, open_angle());
  for (bool left : {true, false}) {
    FootPlan& f = left ? plan_.left_foot : plan_.right_foot;
    f.start = foot_position(body_, stance_, left);
    f.start_yaw = foot_yaw(stance_, left);
  }
  plan_.pelvis_xz.set(0, stance_.centre);
  plan_.pelvis_yaw.set(0, stance_.yaw);

  idle(rng_.uniform(1.5, 2.5));
  greet();
  listen(rng_.uniform(2.0, 3.2));
  // The visitor sometimes moves during the explanation.
  if (rng_.chance(0.45)) {
    const double at = t_ + rng_.uniform(4.0, req_.explain_s - 6.0);
    const Vec3 now = plan_.visitor_root.at(at);
    Vec3 to = now + Vec3(rng_.uniform(-0.9, 0.9), 0, rng_.uniform(-0.4, 0.4));
    to.z() = std::clamp(to.z(), 0.9, 2.5);
    if (std::abs(to.x() - 0.6) < 0.5) to.z() = std::max(to.z(), 1.3);
    plan_.visitor_root.move(at, at + rng_.uniform(1.5, 3.0), to);
  }
  explain(req_.explain_s);
  if (rng_.chance(0.7)) point_space();
  listen(rng_.uniform(1.2, 2.0));
  farewell();
  idle(rng_.uniform(1.0, 1.5));
  plan_.states.back().end_s = t_;
  plan_.duration_s = t_;
}

}  // namespace

TakePlan plan_take(const Body& body, const BoardGeometry& board, const TakeRequest& request) {
  TakePlan plan;
  plan.name = request.name;
  Planner(body, board, request, plan).run();
  return plan;
}

}  // namespace kiosk::performer
