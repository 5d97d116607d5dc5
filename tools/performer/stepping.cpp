// Stances and side-steps (human-motion.md "Stepping, standing, gaze": a side-step is
// 0.2–0.35 m and 0.5–0.8 s; weight shifts to the stance leg first; planted feet do not slide).
#include "performer/stepping.hpp"

#include <algorithm>

namespace kiosk::performer {
namespace {

constexpr double kFootHalfSpacing = 0.13;  // ankle centres about 0.26 m apart
constexpr double kToeOut = 0.10;           // rad, each foot
constexpr double kMaxFootStep = 0.32;      // m
constexpr double kShoulderWallGap = 0.38;  // m from the wall to the pointing shoulder
constexpr double kBehindM = 0.06;          // a target farther behind the shoulder needs a step
// The pointing shoulder stands beside the targets: 0.22 m right of their middle and at least
// 0.12 m right of the rightmost, so the torso and the upper arm cover the board right of what
// is pointed at, not the point itself. Targets kNearM–kFarM left of the shoulder are in reach
// without a step. Farther out (0.26 m right of the middle and more) the runtime's transitions
// got faster than the capture (evaluate's speed ratio 1.2–1.5 on the default content).
constexpr double kShoulderSideM = 0.22;
constexpr double kNearM = 0.06, kFarM = 0.42;

}  // namespace

Vec3 foot_position(const Body& body, const Stance& s, bool left) {
  Vec3 p = s.centre + left_of(s.yaw) * (left ? kFootHalfSpacing : -kFootHalfSpacing);
  p.y() = body.ankle_height_m;
  return p;
}

double foot_yaw(const Stance& s, bool left) { return s.yaw + (left ? kToeOut : -kToeOut); }

Vec3 right_shoulder_at(const Body& body, const Stance& s) {
  Vec3 p = s.centre - left_of(s.yaw) * body.shoulder_half_width_m;
  p.y() = body.shoulder_height_m;
  return p;
}

Stance stance_for(const Body& body, const std::vector<Vec3>& points, double open_rad) {
  // Facing along the wall to the left (−x), opened toward the room by open_rad.
  const Vec3 facing(-std::cos(open_rad), 0, std::sin(open_rad));
  Stance s;
  s.yaw = std::atan2(facing.x(), facing.z());
  double right = -1e9, mid = 0;
  for (const Vec3& q : points) right = std::max(right, q.x()), mid += q.x() / double(points.size());
  // Beside the targets: right of the rightmost, and near enough to the leftmost to reach it.
  const Vec3 shoulder(std::max(right + kNearM + 0.06, mid + kShoulderSideM), 0, kShoulderWallGap);
  s.centre = shoulder + left_of(s.yaw) * body.shoulder_half_width_m;
  s.centre.y() = 0;
  return s;
}

bool stance_reaches(const Body& body, const Stance& s, const std::vector<Vec3>& points, double reach_fraction) {
  const Vec3 shoulder = right_shoulder_at(body, s);
  for (const Vec3& q : points) {
    if ((q - shoulder).norm() > reach_fraction * body.comfortable_reach_m()) return false;
    const double dx = q.x() - shoulder.x();
    if (dx > -kNearM || dx < -kFarM) return false;
    // Not behind the shoulder's frontal plane (the trunk turns ~15° toward the hand, no more).
    if ((q - shoulder).dot(facing_of(s.yaw)) < -kBehindM) return false;
  }
  return true;
}

namespace {

void step_foot(FootPlan& foot, double t0, double t1, const Vec3& to, double yaw_to, Rng& rng) {
  const FootState now = foot_at(foot, t0);
  FootStep st;
  st.start_s = t0;
  st.end_s = t1;
  st.from = now.ankle;
  st.to = to;
  st.yaw_from = now.yaw;
  st.yaw_to = yaw_to;
  st.lift_m = rng.uniform(0.035, 0.06);
  foot.steps.push_back(st);
}

Vec3 weight_over(const Vec3& centre, const Vec3& foot, double share) {
  Vec3 p = centre + (foot - centre) * share;
  p.y() = 0;
  return p;
}

}  // namespace

double plan_steps(const Body& body, const Stance& from, const Stance& to, double t0, Rng& rng, TakePlan& plan) {
  const Vec3 dl = foot_position(body, to, true) - foot_position(body, from, true);
  const Vec3 dr = foot_position(body, to, false) - foot_position(body, from, false);
  const int pairs = std::max(1, static_cast<int>(std::ceil(std::max(dl.norm(), dr.norm()) / kMaxFootStep)));
  const Vec3 motion = to.centre - from.centre;
  double t = t0;
  Stance cur = from;
  for (int i = 1; i <= pairs; ++i) {
    const double a = double(i) / pairs;
    Stance next;
    next.centre = from.centre + motion * a;
    next.yaw = from.yaw + (to.yaw - from.yaw) * a;
    // The foot on the side the body moves to leads.
    const Vec3 lnow = foot_position(body, cur, true), rnow = foot_position(body, cur, false);
    const bool left_leads = (lnow - rnow).dot(motion) >= 0;
    FootPlan& lead = left_leads ? plan.left_foot : plan.right_foot;
    FootPlan& trail = left_leads ? plan.right_foot : plan.left_foot;
    const Vec3 trail_now = left_leads ? rnow : lnow;
    const Vec3 lead_next = foot_position(body, next, left_leads);
    const Vec3 trail_next = foot_position(body, next, !left_leads);
    const double swing1 = rng.uniform(0.45, 0.6), swing2 = rng.uniform(0.45, 0.6);
    const double shift = rng.uniform(0.22, 0.3);
    // Weight onto the trailing foot, lead foot swings, weight onto the landed lead foot,
    // trailing foot follows, weight back to the middle.
    plan.pelvis_xz.move(t, t + shift, weight_over(cur.centre, trail_now, 0.45));
    const double lead_up = t + shift, lead_down = lead_up + swing1;
    step_foot(lead, lead_up, lead_down, lead_next, foot_yaw(next, left_leads), rng);
    plan.pelvis_xz.move(lead_down - 0.15, lead_down + 0.2, weight_over(next.centre, lead_next, 0.45));
    const double trail_up = lead_down + 0.2, trail_down = trail_up + swing2;
    step_foot(trail, trail_up, trail_down, trail_next, foot_yaw(next, !left_leads), rng);
    plan.pelvis_xz.move(trail_down - 0.1, trail_down + 0.25, next.centre);
    plan.pelvis_yaw.move(t, trail_down, next.yaw);
    t = trail_down + 0.25;
    cur = next;
  }
  return t;
}

FootState foot_at(const FootPlan& foot, double t) {
  FootState s;
  s.ankle = foot.start;
  s.yaw = foot.start_yaw;
  for (const FootStep& st : foot.steps) {
    if (t >= st.end_s) {
      s.ankle = st.to;
      s.yaw = st.yaw_to;
      continue;
    }
    if (t > st.start_s) {
      const double tau = (t - st.start_s) / (st.end_s - st.start_s);
      // The foot arrives over its spot a little before it sets down, as a foot is placed: a
      // foot still gliding the last millimetres on the floor would slide.
      const double a = minimum_jerk(std::min(1.0, tau / 0.9));
      s.ankle = st.from + (st.to - st.from) * a;
      s.ankle.y() = st.from.y() + st.lift_m * std::sin(M_PI * tau);
      s.yaw = st.yaw_from + (st.yaw_to - st.yaw_from) * a;
      s.pitch = 0.25 * std::sin(M_PI * tau) * (1 - tau);  // toe-off, flat landing
      s.planted = false;
    }
    break;
  }
  return s;
}

}  // namespace kiosk::performer
