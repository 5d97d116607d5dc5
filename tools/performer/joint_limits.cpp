// Joint-range measures (human-motion.md "Joint ranges", active range of motion, degrees).
#include "performer/joint_limits.hpp"

#include <cmath>

namespace kiosk::performer {
namespace {

using V = Eigen::Vector3d;

double deg(double rad) { return rad * 180.0 / M_PI; }

double angle_between(const V& a, const V& b) { return deg(std::atan2(a.cross(b).norm(), a.dot(b))); }

// Swing-twist split of q about unit axis a: twist angle (signed) and swing angle, degrees.
void swing_twist(const Eigen::Quaterniond& q, const V& a, double& twist_deg, V& swing_vec_deg) {
  const V v(q.x(), q.y(), q.z());
  const V proj = v.dot(a) * a;
  Eigen::Quaterniond twist(q.w(), proj.x(), proj.y(), proj.z());
  if (twist.norm() < 1e-12) twist = Eigen::Quaterniond::Identity();
  twist.normalize();
  double ang = 2 * std::atan2(V(twist.x(), twist.y(), twist.z()).dot(a), twist.w());
  if (ang > M_PI) ang -= 2 * M_PI;
  if (ang < -M_PI) ang += 2 * M_PI;
  twist_deg = deg(ang);
  const Eigen::Quaterniond swing = q * twist.conjugate();
  const Eigen::AngleAxisd aa(swing.normalized());
  double sa = aa.angle();
  if (sa > M_PI) sa -= 2 * M_PI;
  swing_vec_deg = aa.axis() * deg(sa);
}

}  // namespace

JointLimitCheck::JointLimitCheck(const dataset::Dataset& dataset, const Skeleton& skeleton)
    : skeleton_(skeleton), dataset_(dataset) {
  rest_.resize(static_cast<std::size_t>(skeleton.joint_count()));
  std::vector<Eigen::Quaternionf> rest_rot(rest_.size(), Eigen::Quaternionf::Identity());
  std::vector<Eigen::Quaternionf> out_rot(rest_.size());
  local_to_model(skeleton, PoseView{Eigen::Vector3f::Zero(), rest_rot}, rest_, out_rot);
}

int JointLimitCheck::joint(const std::string& role) {
  auto it = joints_.find(role);
  if (it != joints_.end()) return it->second;
  int j = -1;
  const std::string name = dataset_.joint_for(role);
  if (!name.empty())
    if (auto found = skeleton_.find(name)) j = *found;
  joints_[role] = j;
  return j;
}

void JointLimitCheck::record(const std::string& name, double value, double limit) {
  LimitStat& s = stats_[name];
  s.limit_deg = limit;
  if (value > s.max_deg) {
    s.max_deg = value;
    s.worst_at = where_;
  }
  if (value > limit + kToleranceDeg) ++s.violations;
}

long JointLimitCheck::violations() const {
  long n = 0;
  for (const auto& [name, s] : stats_) n += s.violations;
  return n;
}

void JointLimitCheck::add_frame(std::span<const Eigen::Vector3f> positions,
                                std::span<const Eigen::Quaternionf> rotations) {
  p_ = positions;
  q_ = rotations;
  arm(true);
  arm(false);
  leg(true);
  leg(false);
  trunk_and_neck();
  hand();
  first_ = false;
}

void JointLimitCheck::arm(bool left) {
  const std::string side = left ? "left_" : "right_";
  const int s = joint(side + "shoulder"), e = joint(side + "elbow"), w = joint(side + "wrist");
  const int ls = joint("left_shoulder"), rs = joint("right_shoulder"), ch = joint("chest"), nk = joint("neck");
  if (s < 0 || e < 0 || w < 0) {
    if (first_) skipped_.push_back(side + "elbow/shoulder (needs " + side + "shoulder, elbow, wrist)");
    return;
  }
  auto P = [&](int j) { return V(p_[j].cast<double>()); };
  record(side + "elbow_flexion", angle_between(P(e) - P(s), P(w) - P(e)), 145);
  if (ls < 0 || rs < 0 || ch < 0 || nk < 0) return;
  // Chest frame from positions: r to the person's right, u up the spine, f = u × r forward.
  const V r = (P(rs) - P(ls)).normalized();
  V u = P(nk) - P(ch);
  u = (u - u.dot(r) * r).normalized();
  const V f = u.cross(r);
  const V out = left ? V(-r) : r;
  const V d = (P(e) - P(s)).normalized();
  record(side + "shoulder_extension", deg(std::asin(std::clamp(-d.dot(f), -1.0, 1.0))), 60);
  // Adduction is a frontal-plane range (from the arm hanging at the side); an arm reaching
  // forward across the chest is horizontal adduction, which has a far wider range.
  if (d.dot(u) < -0.3 && std::abs(d.dot(f)) < 0.5)
    record(side + "shoulder_adduction", deg(std::atan2(-d.dot(out), -d.dot(u))), 30);
}

void JointLimitCheck::leg(bool left) {
  const std::string side = left ? "left_" : "right_";
  const int h = joint(side + "hip"), k = joint(side + "knee"), a = joint(side + "ankle"), t = joint(side + "toe");
  const int lh = joint("left_hip"), rh = joint("right_hip"), pel = joint("pelvis"), ch = joint("chest");
  if (h < 0 || k < 0 || a < 0) {
    if (first_) skipped_.push_back(side + "knee/hip (needs " + side + "hip, knee, ankle)");
    return;
  }
  auto P = [&](int j) { return V(p_[j].cast<double>()); };
  record(side + "knee_flexion", angle_between(P(k) - P(h), P(a) - P(k)), 135);
  if (t >= 0) {
    auto R = [&](int j) { return V(rest_[j].cast<double>()); };
    // Neutral ankle: the rest pose's angle when the rest pose stands (shank within 20° of
    // straight down), else 70° (a standing foot, ankle to ball of the foot).
    const V up = dataset_.up_axis == dataset::UpAxis::kY ? V(0, 1, 0) : V(0, 0, 1);
    const bool standing_rest = angle_between(R(a) - R(k), -up) < 20;
    const double rest = standing_rest ? angle_between(R(a) - R(k), R(t) - R(a)) : 70.0;
    const double now = angle_between(P(a) - P(k), P(t) - P(a));
    record(side + "ankle_dorsiflexion", rest - now, 20);
    record(side + "ankle_plantarflexion", now - rest, 50);
  }
  if (lh < 0 || rh < 0 || pel < 0 || ch < 0) return;
  const V r = (P(rh) - P(lh)).normalized();
  V u = P(ch) - P(pel);
  u = (u - u.dot(r) * r).normalized();
  const V f = u.cross(r);
  const V out = left ? V(-r) : r;
  const V d = (P(k) - P(h)).normalized();
  const double flex = deg(std::atan2(d.dot(f), -d.dot(u)));
  record(side + "hip_flexion", flex, 120);
  record(side + "hip_extension", -flex, 20);
  // Out of the sagittal plane: well defined however far the thigh is flexed (climbing).
  const double abd = deg(std::asin(std::clamp(d.dot(out), -1.0, 1.0)));
  record(side + "hip_abduction", abd, 45);
  record(side + "hip_adduction", -abd, 30);
}

void JointLimitCheck::trunk_and_neck() {
  const int pel = joint("pelvis"), ch = joint("chest"), nk = joint("neck"), hd = joint("head"), lh = joint("left_hip"),
            rh = joint("right_hip");
  auto R = [&](int j) { return V(rest_[j].cast<double>()); };
  auto Q = [&](int j) { return q_[j].cast<double>(); };
  const int ls = joint("left_shoulder"), rs = joint("right_shoulder");
  auto P = [&](int j) { return V(p_[j].cast<double>()); };
  if (pel >= 0 && ch >= 0 && lh >= 0 && rh >= 0 && ls >= 0 && rs >= 0) {
    // From positions, so a skeleton's rest convention does not matter: the spine's lean in a
    // frame of the hip line and the vertical, and the twist of the shoulder line against the
    // hip line about the spine.
    const V up = dataset_.up_axis == dataset::UpAxis::kY ? V(0, 1, 0) : V(0, 0, 1);
    V right = P(rh) - P(lh);
    right = (right - right.dot(up) * up).normalized();
    const V fwd = up.cross(right);
    const V spine = (P(ch) - P(pel)).normalized();
    const double flex = deg(std::atan2(spine.dot(fwd), spine.dot(up)));
    record("trunk_flexion", flex, 80);
    record("trunk_extension", -flex, 25);
    record("trunk_lateral_bend", std::abs(deg(std::asin(std::clamp(spine.dot(right), -1.0, 1.0)))), 30);
    V hips = P(rh) - P(lh), shoulders = P(rs) - P(ls);
    hips -= hips.dot(spine) * spine;
    shoulders -= shoulders.dot(spine) * spine;
    record("trunk_rotation", angle_between(hips, shoulders), 35);
  } else if (first_) {
    skipped_.push_back("trunk (needs pelvis, chest, left/right hip, left/right shoulder)");
  }
  if (ch >= 0 && nk >= 0 && hd >= 0) {
    const V axis = (R(hd) - R(nk)).normalized();
    const Eigen::Quaterniond rel = Q(ch).conjugate() * Q(hd);
    double twist;
    V swing;
    swing_twist(rel, axis, twist, swing);
    record("neck_rotation", std::abs(twist), 70);
    record("neck_swing", swing.norm(), 55);  // flexion 45 / extension 55 / lateral 40: the widest
  } else if (first_) {
    skipped_.push_back("neck (needs chest, neck, head)");
  }
}

void JointLimitCheck::hand() {
  const int e = joint("right_elbow"), w = joint("right_wrist"), i1 = joint("right_index1"), i2 = joint("right_index2"),
            i3 = joint("right_index3"), tip = joint("right_index_tip");
  auto P = [&](int j) { return V(p_[j].cast<double>()); };
  if (e < 0 || w < 0 || i1 < 0) {
    if (first_) skipped_.push_back("wrist/index (needs right_elbow, right_wrist, right_index1..tip)");
    return;
  }
  record("right_wrist_bend", angle_between(P(w) - P(e), P(i1) - P(w)), 70);  // extension 70, flexion 80: the tighter
  if (i2 < 0 || i3 < 0 || tip < 0) return;
  record("right_index_mcp", angle_between(P(i1) - P(w), P(i2) - P(i1)), 90);
  record("right_index_pip", angle_between(P(i2) - P(i1), P(i3) - P(i2)), 100);
  record("right_index_dip", angle_between(P(i3) - P(i2), P(tip) - P(i3)), 80);
}

}  // namespace kiosk::performer
