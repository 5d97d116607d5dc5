// Pose synthesis. Body frame of every joint at rest: x left, y up, z forward (body.hpp).
#include "performer/pose.hpp"

#include <algorithm>
#include <cmath>

#include "performer/stepping.hpp"

namespace kiosk::performer {
namespace {

Quat rot_x(double a) { return Quat(Eigen::AngleAxisd(a, Vec3::UnitX())); }
Quat rot_y(double a) { return Quat(Eigen::AngleAxisd(a, Vec3::UnitY())); }
Quat rot_z(double a) { return Quat(Eigen::AngleAxisd(a, Vec3::UnitZ())); }

// Orthonormal basis with first axis along a and second in the plane of a and b.
Eigen::Matrix3d basis(const Vec3& a, const Vec3& b) {
  Eigen::Matrix3d m;
  const Vec3 e1 = a.normalized();
  Vec3 e2 = b - b.dot(e1) * e1;
  if (e2.norm() < 1e-9) e2 = e1.unitOrthogonal();
  e2.normalize();
  m.col(0) = e1;
  m.col(1) = e2;
  m.col(2) = e1.cross(e2);
  return m;
}

// The rotation taking (rest_dir, rest_ref) to (dir, ref).
Quat align(const Vec3& rest_dir, const Vec3& rest_ref, const Vec3& dir, const Vec3& ref) {
  return Quat(basis(dir, ref) * basis(rest_dir, rest_ref).transpose()).normalized();
}

// Two-bone IK: elbow (or knee) position for root s, end target w, lengths a, b, bending toward
// `pole`; the reach is clamped to max_fraction of a + b (never locked straight).
struct TwoBone {
  Vec3 mid, end;
};
TwoBone two_bone(const Vec3& s, const Vec3& w, double a, double b, const Vec3& pole, double max_fraction) {
  Vec3 v = w - s;
  double d = v.norm();
  const Vec3 dir = d > 1e-9 ? Vec3(v / d) : Vec3(0, -1, 0);
  // Never fold tighter than 140° of flexion, never lock straight.
  const double d_min = std::sqrt(a * a + b * b - 2 * a * b * std::cos(40.0 * M_PI / 180));
  d = std::clamp(d, std::max(d_min, std::abs(a - b) + 1e-4), max_fraction * (a + b));
  const double cos_a = std::clamp((a * a + d * d - b * b) / (2 * a * d), -1.0, 1.0);
  Vec3 p = pole - pole.dot(dir) * dir;
  if (p.norm() < 1e-9) p = dir.unitOrthogonal();
  p.normalize();
  TwoBone r;
  r.mid = s + a * (cos_a * dir + std::sqrt(1 - cos_a * cos_a) * p);
  r.end = s + d * dir;
  return r;
}

// Shoulder extension (the upper arm behind the chest's frontal plane) stays 5° inside the 60°
// active range of human-motion.md: the check measures the chest frame from joint positions.
constexpr double kMaxShoulderExtensionRad = 55.0 * M_PI / 180;
constexpr double kPoleBackTilt = 1.25;  // how far a lowered arm's elbow pole leans backward

const Vec3 kDown(0, -1, 0);
const Vec3 kArmHingeRest(-1, 0, 0);  // elbow flexes the forearm toward +z
const Vec3 kLegHingeRest(1, 0, 0);   // knee flexes the shank toward −z
// Forearm pronation of the pointing hand: 75° of the 80° range (human-motion.md) from the
// palm-in neutral turns the palm down.
constexpr double kPronationRad = 75.0 * M_PI / 180;

// On the way out and back the hand swings on an arc about the shoulder: direction and
// distance from the shoulder are interpolated separately, so the hand never comes closer to
// the shoulder than its two ends. (A straight line from the thigh to the map passes close to
// the shoulder: the elbow folds shut and the wrist sweeps through the swivel pole, which
// flipped the upper arm and hand by ~3 rad in one frame.)
Vec3 swing_between(const Vec3& s, const Vec3& from, const Vec3& to, double blend) {
  blend = std::clamp(blend, 0.0, 1.0);
  if (blend <= 0) return from;
  if (blend >= 1) return to;
  const Vec3 a = from - s, b = to - s;
  const double da = a.norm(), db = b.norm();
  if (da < 1e-9 || db < 1e-9) return (1 - blend) * from + blend * to;
  const Quat q = Quat::FromTwoVectors(a / da, b / db);
  const Vec3 dir = Quat::Identity().slerp(blend, q) * (a / da);
  return s + ((1 - blend) * da + blend * db) * dir;
}

// The elbow swivel pole, in the chest frame: out by the take's swivel style and down for a
// raised arm; for a lowered arm it turns backward (behind the shoulder-to-wrist line), so
// the pole never lines up with the arm: near that line the elbow would whirl about the
// shoulder-to-wrist axis from one frame to the next. A hand low and to the side with the elbow
// bent would put the upper arm too far behind: solve_right_arm leans the pole less (back_tilt).
Vec3 elbow_pole(const Quat& chest, const Vec3& shoulder_to_wrist, double swivel, double back_tilt) {
  const Vec3 d = chest.conjugate() * shoulder_to_wrist.normalized();
  return chest * Vec3(-swivel, -1, -back_tilt * std::max(0.0, -d.y())).normalized();
}

// World rotation of the right forearm (bone along local −y, elbow hinge along local −x).
Quat forearm_rotation(const Vec3& s, const Vec3& elbow, const Vec3& wrist, const Vec3& pole) {
  const Vec3 du = (elbow - s).normalized(), df = (wrist - elbow).normalized();
  Vec3 hinge = du.cross(df);
  if (hinge.norm() < 1e-6) hinge = du.cross(pole);
  return align(kDown, kArmHingeRest, df, hinge);
}

// The right hand: relaxed it continues the forearm, palm in; pointing (point = 1) it is
// pronated about the forearm axis (palm down) and swung, without twist, onto u_point.
// The swing stays within kMaxWristBendRad of the forearm (the wrist's range; the chain is then
// solved to where this hand puts the wrist, so the fingertip still lands on its target).
constexpr double kMaxWristBendRad = 66.0 * M_PI / 180;  // 70° extension, 80° flexion: the tighter, less a margin
Quat pointing_hand(const Quat& forearm, const Vec3& u_point, double point) {
  const Vec3 axis = forearm * kDown;
  const double bend = std::atan2(axis.cross(u_point).norm(), axis.dot(u_point));
  // A soft limit (tanh): a hard one makes the hand, and through it the wrist target, jump with
  // small changes of the forearm.
  const double wanted = bend * point;
  const double share = bend > 1e-9 ? kMaxWristBendRad * std::tanh(wanted / kMaxWristBendRad) / bend : point;
  const Quat swing = Quat::Identity().slerp(share, Quat::FromTwoVectors(axis, u_point));
  return (swing * forearm * rot_y(kPronationRad * point)).normalized();
}

constexpr double kArmMaxReach = 0.985;  // of upper arm + forearm: the elbow keeps ≥ ~14° flexion
constexpr double kLegMaxReach = 0.993;  // soft knees

}  // namespace

PoseSolver::PoseSolver(const Body& body, const Skeleton& skeleton) : body_(body) {
  for (int j = 0; j < skeleton.joint_count(); ++j) {
    offsets_.push_back(skeleton.rest_offsets[j].cast<double>());
    parents_.push_back(skeleton.parents[j]);
  }
  rot_.assign(offsets_.size(), Quat::Identity());
  pos_.assign(offsets_.size(), Vec3::Zero());
  local_.assign(offsets_.size(), Quat::Identity());
}

void PoseSolver::set_global(int j, const Quat& global) {
  const int p = parents_[j];
  rot_[j] = global;
  local_[j] = (rot_[p].conjugate() * global).normalized();
  pos_[j] = pos_[p] + rot_[p] * offsets_[j];
}

void PoseSolver::set_local(int j, const Quat& local) {
  const int p = parents_[j];
  local_[j] = local;
  rot_[j] = (rot_[p] * local).normalized();
  pos_[j] = pos_[p] + rot_[p] * offsets_[j];
}

void PoseSolver::solve_pelvis(const TakePlan& plan, double t) {
  const FootState lf = foot_at(plan.left_foot, t), rf = foot_at(plan.right_foot, t);
  left_ankle_ = lf.ankle;
  right_ankle_ = rf.ankle;
  left_yaw_ = lf.yaw;
  right_yaw_ = rf.yaw;
  left_pitch_ = lf.pitch;
  right_pitch_ = rf.pitch;
  // Quiet standing sway of about half a centimetre (human-motion.md), two slow incommensurate
  // periods so it never repeats exactly.
  const double ph = plan.sway_phase;
  Vec3 p = plan.pelvis_xz.at(t);
  p.x() += 0.004 * std::sin(2 * M_PI * t / 5.3 + ph) + 0.002 * std::sin(2 * M_PI * t / 2.9 + 2 * ph);
  p.z() += 0.003 * std::sin(2 * M_PI * t / 7.1 + 3 * ph);
  const double yaw = plan.pelvis_yaw.at(t);
  const double bow = plan.bow_rad.at(t);
  // The pelvis drops a little toward the swing side and tilts with the weight.
  const Vec3 mid = 0.5 * (left_ankle_ + right_ankle_);
  const double shift = left_of(yaw).dot(p - mid);  // + toward the left foot
  const Quat r = rot_y(yaw) * rot_x(0.3 * bow) * rot_z(std::clamp(-0.4 * shift, -0.05, 0.05));
  double y = body_.root_height_m - 0.006 + 0.001 * std::sin(2 * M_PI * t / plan.breath_period_s);
  // Keep both ankles reachable: the hip-to-ankle distance never exceeds kLegMaxReach of the leg.
  const double leg = kLegMaxReach * (body_.thigh_m + body_.shank_m);
  for (int hip : {int(kLeftHip), int(kRightHip)}) {
    const Vec3 off = r * offsets_[hip];
    const Vec3 ankle = hip == kLeftHip ? left_ankle_ : right_ankle_;
    const double h = std::hypot(p.x() + off.x() - ankle.x(), p.z() + off.z() - ankle.z());
    if (h < leg) y = std::min(y, ankle.y() + std::sqrt(leg * leg - h * h) - off.y());
  }
  p.y() = y;
  rot_[kHips] = r;
  local_[kHips] = r;
  pos_[kHips] = p;
}

void PoseSolver::solve_trunk(const TakePlan& plan, double t) {
  const Quat& pelvis = rot_[kHips];
  const Vec3 fwd = pelvis * Vec3::UnitZ(), left = pelvis * Vec3::UnitX();
  auto yaw_to = [&](const Vec3& q) {
    const Vec3 d = q - pos_[kHips];
    return std::atan2(d.dot(left), d.dot(fwd));
  };
  const double w_vis = plan.gaze.visitor_weight(t);
  const Vec3 visitor = plan.visitor_root.at(t);
  // The torso opens toward the listener while talking to them (also one well to the side of
  // the opened stance: up to 69° away) and turns toward the map while pointing; at most ~26°
  // of the 35° trunk rotation range (a larger share toward the listener turned the shoulder
  // and wrist faster than a person's at some performer seeds).
  const double arm_out = plan.arm_blend.at(t);
  double twist = 0.45 * w_vis * (1 - 0.85 * arm_out) * std::clamp(yaw_to(visitor), -1.2, 1.2);
  twist += 0.25 * arm_out * (1 - w_vis) * std::clamp(yaw_to(plan.arm_target.at(t)), -0.9, 0.9);
  twist = std::clamp(twist, -0.45, 0.45);
  const double breath = 0.012 * std::sin(2 * M_PI * t / plan.breath_period_s);
  const double flex = 0.7 * plan.bow_rad.at(t) + 0.03;  // a slight forward carriage
  set_local(kSpine, rot_y(0.4 * twist) * rot_x(0.4 * flex));
  set_local(kChest, rot_y(0.6 * twist) * rot_x(0.6 * flex - breath));
}

void PoseSolver::solve_head(const TakePlan& plan, double t) {
  set_local(kNeck, Quat::Identity());
  const Vec3 eye = pos_[kNeck] + rot_[kChest] * Vec3(0, 0.11, 0.06);
  const GazeAngles g = plan.gaze.angles(t, {eye, rot_[kChest], plan.visitor_face(t)});
  // Neck rotation 70° each side, flexion 45°, extension 55°: stay inside with a margin.
  const double yaw = std::clamp(g.yaw, -1.1, 1.1);
  const double pitch = std::clamp(g.pitch + plan.nod_rad.at(t), -0.6, 0.65);
  set_local(kNeck, rot_y(0.4 * yaw) * rot_x(0.4 * pitch));
  set_local(kHead, rot_y(0.6 * yaw) * rot_x(0.6 * pitch));
  set_local(kHeadEnd, Quat::Identity());
}

void PoseSolver::solve_right_arm(const TakePlan& plan, double t) {
  const Quat& chest = rot_[kChest];
  const Vec3 target_out = plan.arm_target.at(t);
  const double blend = plan.arm_blend.at(t);
  // The shoulder girdle rises a little when the hand goes above the shoulder.
  const double raise = std::clamp((target_out.y() - pos_[kChest].y() - 0.15) * 0.35 * blend, 0.0, 0.12);
  set_local(kRightCollar, rot_z(-raise));
  set_local(kRightShoulder, Quat::Identity());
  const Vec3 s = pos_[kRightShoulder];
  const double a = body_.upper_arm_m, b = body_.forearm_m;
  // Relaxed arm: hanging slightly out and forward, elbow bent ~15°, palm toward the thigh.
  const Vec3 rest_upper = chest * Vec3(-0.07, -1, 0.04).normalized();
  const Vec3 chest_fwd = chest * Vec3::UnitZ(), chest_left = chest * Vec3::UnitX();
  const Vec3 bend = (chest_fwd - chest_fwd.dot(rest_upper) * rest_upper).normalized();
  const Vec3 rest_fore = std::cos(0.26) * rest_upper + std::sin(0.26) * bend;
  const double point = plan.pointing.at(t), board = plan.on_board.at(t);
  const double c1 = 0.35 + (0.06 - 0.35) * point, c2 = 0.45 + (0.08 - 0.45) * point, c3 = 0.30 + (0.05 - 0.30) * point;
  const double l1 = 0.44 * body_.index_m, l2 = 0.30 * body_.index_m, l3 = 0.26 * body_.index_m;
  const Vec3 tip_local = Vec3(0, -body_.hand_to_knuckle_m, 0) +
                         rot_z(c1) * (Vec3(0, -l1, 0) + rot_z(c2) * (Vec3(0, -l2, 0) + rot_z(c3) * Vec3(0, -l3, 0)));
  const Quat rest_hand = align(kDown, Vec3::UnitX(), rest_fore, chest_left);
  const Vec3 rest_tip = s + a * rest_upper + b * rest_fore + rest_hand * tip_local;
  Vec3 target = swing_between(s, rest_tip, target_out, blend);
  target.z() += plan.lift_m.at(t);
  // Pointing hand: the index continues the forearm (wrist near neutral), tilted a little into
  // the board when touching it, forearm pronated (palm down). Relaxed hand: along the forearm,
  // palm in. The hand's roll comes from the forearm (pronation about its own axis), never from
  // a world "palm" direction, which the hand axis can sweep through.
  // The arm for an elbow pole: first solved as if forearm and hand were one straight segment
  // to find where the forearm points, then the wrist bent slightly and the real two-bone chain
  // solved to the wrist. Two fixed passes (no data-dependent branching, so the pose is
  // continuous in time): the forearm frame of the straight solve, then of the real chain.
  struct Arm {
    Vec3 pole;
    TwoBone ik;
    Quat hand;
  };
  auto solve_for = [&](double back_tilt) {
    Arm arm{elbow_pole(chest, target - s, plan.elbow_swivel, back_tilt), {}, {}};
    const TwoBone straight = two_bone(s, target, a, b + tip_local.norm(), arm.pole, 0.995);
    const Vec3 u_point = ((target - straight.mid).normalized() + 0.25 * board * Vec3(0, 0, -1)).normalized();
    Quat forearm = forearm_rotation(s, straight.mid, target, arm.pole);
    arm.hand = pointing_hand(forearm, u_point, point);
    arm.ik = two_bone(s, target - arm.hand * tip_local, a, b, arm.pole, kArmMaxReach);
    forearm = forearm_rotation(s, arm.ik.mid, arm.ik.end, arm.pole);
    arm.hand = pointing_hand(forearm, u_point, point);
    arm.ik = two_bone(s, target - arm.hand * tip_local, a, b, arm.pole, kArmMaxReach);
    return arm;
  };
  auto extension = [&](const Arm& arm) { return -(arm.ik.mid - s).normalized().dot(chest_fwd); };
  // The pole leans back as far as the shoulder's range allows: the largest tilt whose upper arm
  // stays in range. The extension is not monotonic in the tilt, so the first tilt in range is
  // found walking down in small steps, then refined by bisection within the step: it moves
  // smoothly from frame to frame, where a bisection over the whole span jumps between roots.
  const double max_ext = std::sin(kMaxShoulderExtensionRad);
  Arm arm = solve_for(kPoleBackTilt);
  if (extension(arm) > max_ext) {
    constexpr double kStep = 0.05, kLowest = -1.0;
    double too_far = kPoleBackTilt, ok = kLowest;
    for (double tilt = kPoleBackTilt - kStep; tilt > kLowest; tilt -= kStep) {
      if (extension(solve_for(tilt)) <= max_ext) {
        ok = tilt;
        break;
      }
      too_far = tilt;
    }
    for (int i = 0; i < 12 && ok > kLowest; ++i) {
      const double mid = 0.5 * (ok + too_far);
      (extension(solve_for(mid)) <= max_ext ? ok : too_far) = mid;
    }
    arm = solve_for(ok);
  }
  const Vec3& pole = arm.pole;
  const TwoBone& ik = arm.ik;
  const Quat& hand = arm.hand;
  const Vec3 du = (ik.mid - s).normalized(), df = (ik.end - ik.mid).normalized();
  Vec3 hinge = du.cross(df);
  if (hinge.norm() < 1e-6) hinge = du.cross(pole);
  set_global(kRightShoulder, align(kDown, kArmHingeRest, du, hinge));
  set_global(kRightElbow, align(kDown, kArmHingeRest, df, hinge));
  set_global(kRightWrist, hand);
  set_local(kRightIndex1, rot_z(c1));
  set_local(kRightIndex2, rot_z(c2));
  set_local(kRightIndex3, rot_z(c3));
  set_local(kRightIndexTip, Quat::Identity());
}

void PoseSolver::solve_left_arm(const TakePlan& plan, double t) {
  const Quat& chest = rot_[kChest];
  set_local(kLeftCollar, Quat::Identity());
  set_local(kLeftShoulder, Quat::Identity());
  const double g = plan.left_gesture.at(t);
  // Relaxed, or an open hand offered toward the listener (forearm up and out).
  const Vec3 upper = chest * ((1 - g) * Vec3(0.07, -1, 0.04) + g * Vec3(0.3, -0.8, 0.35)).normalized();
  const double flex = 0.26 + g * 1.0;
  const Vec3 fwd = chest * Vec3::UnitZ();
  const Vec3 bend = (fwd - fwd.dot(upper) * upper).normalized();
  const Vec3 fore = std::cos(flex) * upper + std::sin(flex) * bend;
  const Vec3 hinge = upper.cross(fore).normalized();
  set_global(kLeftShoulder, align(kDown, kArmHingeRest, upper, hinge));
  set_global(kLeftElbow, align(kDown, kArmHingeRest, fore, hinge));
  set_global(kLeftWrist, rot_[kLeftElbow] * rot_x(-0.1 * g));
  set_local(kLeftHandEnd, Quat::Identity());
}

void PoseSolver::solve_leg(bool left, const Vec3& ankle, double yaw, double pitch) {
  const int hip = left ? kLeftHip : kRightHip;
  set_local(hip, Quat::Identity());
  const Vec3 h = pos_[hip];
  const Vec3 knee_dir = facing_of(yaw) + left_of(yaw) * (left ? 0.1 : -0.1);  // knees over toes
  const TwoBone ik = two_bone(h, ankle, body_.thigh_m, body_.shank_m, knee_dir, kLegMaxReach);
  const Vec3 du = (ik.mid - h).normalized(), df = (ik.end - ik.mid).normalized();
  Vec3 hinge = du.cross(df);
  if (hinge.norm() < 1e-6) hinge = left_of(yaw);
  set_global(hip, align(kDown, kLegHingeRest, du, hinge));
  set_global(hip + 1, align(kDown, kLegHingeRest, df, hinge));
  set_global(hip + 2, rot_y(yaw) * rot_x(pitch));
  set_local(hip + 3, Quat::Identity());
  set_local(hip + 4, Quat::Identity());
}

void PoseSolver::solve(const TakePlan& plan, double t, WorldPose& out) {
  solve_pelvis(plan, t);
  set_local(kSpine, Quat::Identity());
  solve_trunk(plan, t);
  solve_head(plan, t);
  solve_right_arm(plan, t);
  solve_left_arm(plan, t);
  solve_leg(true, left_ankle_, left_yaw_, left_pitch_);
  solve_leg(false, right_ankle_, right_yaw_, right_pitch_);
  out.root_position = pos_[kHips];
  out.local = local_;
  out.positions = pos_;
}

}  // namespace kiosk::performer
