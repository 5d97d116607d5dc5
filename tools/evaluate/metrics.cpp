#include "metrics.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <string>

#include "planner/inertializer.hpp"

namespace kiosk::evaluate {
namespace {

constexpr float kPointingMaxN = 0.05f;      // fingertip within 5 cm of the board: touching it
constexpr float kOverextended = 0.98f;      // shoulder-to-fingertip share of the arm's length
constexpr float kWallTolerance = 0.001f;    // behind the wall plane by more than this
constexpr int kTransitionWindow = 10;       // ticks after a jump that count as "at the transition"
constexpr float kPlantedSpeed = 0.05f;      // m/s: a foot slower than this is planted
constexpr float kPlantedMaxHeight = 0.19f;  // m: a foot joint (ankle, toe) higher than this is in the air
// Joint ranges (human-motion.md) with 5° tolerance: elbow flexion 145°, wrist 80°, and the
// head's rotation on the chest away from the rest pose (upright, head straight) 70°.
constexpr double kElbowMaxDeg = 150, kWristMaxDeg = 85, kNeckMaxDeg = 75;

double angle_deg(const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b)) * 180.0 / M_PI;
}

bool name_has(const std::string& name, const char* word) {
  std::string lower = name;
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return lower.find(word) != std::string::npos;
}

}  // namespace

Percentiles percentiles(std::vector<double> v) {
  Percentiles p;
  if (v.empty()) return p;
  std::sort(v.begin(), v.end());
  auto at = [&](double q) { return v[std::min(v.size() - 1, static_cast<std::size_t>(q * (v.size() - 1) + 0.5))]; };
  p.median = at(0.5);
  p.p95 = at(0.95);
  p.p99 = at(0.99);
  p.max = v.back();
  return p;
}

// The data's own peak over the same window the transitions are judged on: for each run of
// kTransitionWindow + 1 natural frames of the explain graph, the largest per-joint speed in it.
// Comparing like with like, a ratio of 1 means transitions are as fast as the captured motion.
double captured_speed_p99(const motion::MotionDatabase& db) {
  std::vector<Eigen::Quaternionf> a(db.joint_count()), b(db.joint_count());
  auto explain = db.explain_state();
  if (!explain) return 0;
  std::vector<double> frame_peak(db.frame_count(), -1.0);  // -1: no natural successor
  for (std::uint32_t f : explain->graph_frames) {
    auto next = db.next_frame(f);
    if (!next) continue;
    db.decode_rotations(f, a);
    db.decode_rotations(*next, b);
    double peak = 0;
    for (int j = 0; j < db.joint_count(); ++j)
      if (!db.skeleton().is_end_site[j])
        peak = std::max(peak, double(planner::quat_to_rotation_vector(b[j] * a[j].conjugate()).norm()) * db.fps());
    frame_peak[f] = peak;
  }
  std::vector<double> windows;
  for (std::uint32_t f = 0; f + kTransitionWindow < db.frame_count(); ++f) {
    double peak = 0;
    bool natural = true;
    for (int k = 0; k <= kTransitionWindow && natural; ++k) {
      natural = frame_peak[f + k] >= 0;
      peak = std::max(peak, frame_peak[f + k]);
    }
    if (natural) windows.push_back(peak);
  }
  return percentiles(windows).p99;
}

std::vector<int> foot_joints(const Skeleton& s) {
  std::vector<int> feet;
  for (int j = 0; j < s.joint_count(); ++j)
    if (!s.is_end_site[j] &&
        (name_has(s.names[j], "foot") || name_has(s.names[j], "ankle") || name_has(s.names[j], "toe")))
      feet.push_back(j);
  return feet;
}

VariantMetrics::VariantMetrics(const motion::MotionDatabase& db, const planner::ArmChain& arm)
    : db_(&db), arm_(arm), feet_(foot_joints(db.skeleton())) {
  last_local_.resize(db.joint_count());
  plant_position_.resize(feet_.size());
  last_foot_.resize(feet_.size());
  planted_.assign(feet_.size(), false);
  if (auto head = db.skeleton().find("Head")) {
    head_ = *head;
    // The chest: where the pointing arm's chain hangs from.
    chest_ = db.skeleton().parents[arm.joints[0]];
  }
}

void VariantMetrics::begin_route(const planner::GuidePlayer& player, const planner::RouteExplanation& route) {
  route_ = &route;
  const auto& out = player.output();
  route_start_root_ = out.root_position_m;
  route_start_shoulder_ = out.model_positions_m[arm_.joints[arm_.shoulder_index]];
  travel_leg_ = -1;
}

void VariantMetrics::add_pointing(const planner::GuidePlayer& player) {
  const auto& out = player.output();
  if (out.phase != planner::Phase::kTrace || out.leg < 0) return;
  ++pointing_ticks_;
  if (out.fingertip_world_m.z() <= kPointingMaxN) ++touching_ticks_;
  fingertip_error_mm_.push_back(planner::fingertip_distance_m(*route_, out.leg, out.fingertip_world_m) * 1000.0);
  // The arm's length with the hand as it is: shoulder-elbow + elbow-wrist + wrist-fingertip.
  const auto& j = arm_.joints;
  int s = arm_.shoulder_index;
  const auto& p = out.model_positions_m;
  float length = (p[j[s + 1]] - p[j[s]]).norm() + (p[j[s + 2]] - p[j[s + 1]]).norm() +
                 (out.fingertip_world_m - p[j[s + 2]]).norm();
  float ratio = (out.fingertip_world_m - p[j[s]]).norm() / length;
  reach_ratio_.push_back(ratio);
  if (ratio >= kOverextended) ++overextended_ticks_;
  note_worst_tip(player, ratio);
}

// The worst fingertip ticks and what the planner and the arm did there: how far the captured
// fingertip was from the leg (the frame chosen), the correction's weight, how far the shoulder
// is from the target against the arm's reach (out of reach: the IK clamps), ticks since a jump.
void VariantMetrics::note_worst_tip(const planner::GuidePlayer& player, float reach_ratio) {
  const auto& out = player.output();
  WorstTip w;
  w.error_mm = fingertip_error_mm_.back();
  w.leg = out.leg;
  w.frame = out.frame;
  w.weight = out.correction_weight;
  w.captured_mm = planner::fingertip_distance_m(*route_, out.leg, out.captured_fingertip_world_m) * 1000.0;
  w.target_mm = planner::fingertip_distance_m(*route_, out.leg, out.target_world_m) * 1000.0;
  w.shoulder_to_target_m = (out.target_world_m - out.model_positions_m[arm_.joints[arm_.shoulder_index]]).norm();
  w.reach_m = arm_.full_reach_m;
  w.reach_ratio = reach_ratio;
  w.ticks_since_jump = ticks_since_jump_;
  constexpr std::size_t kKept = 12;
  if (worst_tips_.size() == kKept && w.error_mm <= worst_tips_.back().error_mm) return;
  auto at = std::upper_bound(worst_tips_.begin(), worst_tips_.end(), w,
                             [](const WorstTip& a, const WorstTip& b) { return a.error_mm > b.error_mm; });
  worst_tips_.insert(at, w);
  if (worst_tips_.size() > kKept) worst_tips_.pop_back();
}

void VariantMetrics::add_speed(const planner::TickOutput& out) {
  double peak = 0;
  int peak_joint = -1;
  if (have_last_)
    for (int j = 0; j < db_->joint_count(); ++j) {
      if (db_->skeleton().is_end_site[j]) continue;
      double speed =
          double(planner::quat_to_rotation_vector(out.local_rotations[j] * last_local_[j].conjugate()).norm()) *
          db_->fps();
      if (speed > peak) peak = speed, peak_joint = j;
    }
  std::copy(out.local_rotations.begin(), out.local_rotations.end(), last_local_.begin());
  if (have_last_) tick_peaks_.push_back(peak);
  if (out.jumped) {
    if (ticks_since_jump_ <= kTransitionWindow) finish_transition();
    ticks_since_jump_ = 0;
    current_ = {0, -1, 0, out.leg, last_frame_, out.frame, out.phase};
  }
  have_last_ = true;
  last_frame_ = out.frame;
  if (ticks_since_jump_ <= kTransitionWindow) {
    if (peak > current_.peak_rad_s) {
      current_.peak_rad_s = peak;
      current_.joint = peak_joint;
      current_.tick = ticks_since_jump_;
    }
    if (ticks_since_jump_ == kTransitionWindow) finish_transition();
  }
  ++ticks_since_jump_;
}

void VariantMetrics::finish_transition() { transitions_.push_back(current_); }

void VariantMetrics::add_feet(const planner::TickOutput& out) {
  for (std::size_t i = 0; i < feet_.size(); ++i) {
    Eigen::Vector3f p = out.model_positions_m[feet_[i]];
    Eigen::Vector2f step(p.x() - last_foot_[i].x(), p.z() - last_foot_[i].z());
    bool slow = have_last_ && step.norm() * db_->fps() < kPlantedSpeed && p.y() < kPlantedMaxHeight;
    if (slow && !planted_[i]) plant_position_[i] = p;
    if (slow) {
      Eigen::Vector2f slide(p.x() - plant_position_[i].x(), p.z() - plant_position_[i].z());
      foot_slide_max_m_ = std::max(foot_slide_max_m_, double(slide.norm()));
    }
    planted_[i] = slow;
    last_foot_[i] = p;
  }
}

// For a leg beyond comfortable reach (80 % of the arm) of where the shoulder was when the
// route began, how far the guide's root moved toward it by the middle of its trace.
void VariantMetrics::add_root_travel(const planner::GuidePlayer& player) {
  const auto& out = player.output();
  if (out.phase != planner::Phase::kTrace || out.leg == travel_leg_ || out.leg < 0) return;
  const planner::BoardSegment& leg = player.legs()[out.leg];
  Eigen::Vector2f mid_uv = leg.at(0.5f);
  Eigen::Vector3f mid(mid_uv.x(), mid_uv.y() + db_->board().lower_edge_m, 0.0f);
  if ((mid - route_start_shoulder_).norm() < 0.8f * arm_.full_reach_m) return;
  travel_leg_ = out.leg;
  Eigen::Vector2f toward(mid.x() - route_start_root_.x(), 0.0f);
  Eigen::Vector2f moved(out.root_position_m.x() - route_start_root_.x(),
                        out.root_position_m.z() - route_start_root_.z());
  root_travel_far_m_.push_back(toward.norm() > 1e-4f ? std::max(0.0f, moved.dot(toward.normalized())) : 0.0f);
}

void VariantMetrics::add_tick(const planner::GuidePlayer& player) {
  const planner::TickOutput& out = player.output();
  add_pointing(player);
  add_root_travel(player);
  add_speed(out);
  add_feet(out);
  bool behind = false;
  for (const Eigen::Vector3f& p : out.model_positions_m) behind = behind || p.z() < -kWallTolerance;
  if (behind) ++wall_penetrations_;
  const auto& j = arm_.joints;
  int s = arm_.shoulder_index;
  Eigen::Vector3f upper = out.model_positions_m[j[s + 1]] - out.model_positions_m[j[s]];
  Eigen::Vector3f fore = out.model_positions_m[j[s + 2]] - out.model_positions_m[j[s + 1]];
  Eigen::Vector3f hand = out.fingertip_world_m - out.model_positions_m[j[s + 2]];
  if (angle_deg(upper, fore) > kElbowMaxDeg) ++limit_elbow_;
  if (angle_deg(fore, hand) > kWristMaxDeg) ++limit_wrist_;
  if (head_ >= 0) {
    Eigen::Quaternionf relative = out.model_rotations[chest_].conjugate() * out.model_rotations[head_];
    if (Eigen::AngleAxisf(relative).angle() * 180.0 / M_PI > kNeckMaxDeg) ++limit_neck_;
  }
}

nlohmann::json VariantMetrics::worst_tips_json() const {
  nlohmann::json list = nlohmann::json::array();
  for (const WorstTip& w : worst_tips_)
    list.push_back({{"error_mm", w.error_mm},
                    {"leg", w.leg},
                    {"frame", w.frame},
                    {"correction_weight", w.weight},
                    {"captured_from_leg_mm", w.captured_mm},
                    {"target_from_leg_mm", w.target_mm},
                    {"shoulder_to_target_m", w.shoulder_to_target_m},
                    {"arm_reach_m", w.reach_m},
                    {"reach_ratio", w.reach_ratio},
                    {"ticks_since_jump", w.ticks_since_jump}});
  return list;
}

// Where the fast transitions are: the share of them faster than the data's p99, by the joint
// that peaked, and the fastest few with their frames (what to look at when the ratio rises).
nlohmann::json VariantMetrics::transitions_above(double captured_p99) const {
  static constexpr const char* kPhase[] = {"idle", "approach", "trace"};
  nlohmann::json by_joint = nlohmann::json::object(), worst = nlohmann::json::array();
  std::vector<const TransitionPeak*> fast;
  for (const TransitionPeak& t : transitions_)
    if (t.peak_rad_s > captured_p99 && t.joint >= 0) fast.push_back(&t);
  std::sort(fast.begin(), fast.end(), [](auto* a, auto* b) { return a->peak_rad_s > b->peak_rad_s; });
  for (const TransitionPeak* t : fast) {
    auto& n = by_joint[db_->skeleton().names[t->joint]];
    n = n.is_null() ? 1 : n.get<int>() + 1;
  }
  for (std::size_t i = 0; i < std::min<std::size_t>(fast.size(), 12); ++i) {
    const TransitionPeak& t = *fast[i];
    auto state_name = [&](std::uint32_t f) {
      std::uint32_t s = db_->frame_states()[f];
      return s < db_->state_count() ? std::string(db_->state(s).name) : std::string("none");
    };
    worst.push_back({{"rad_s", t.peak_rad_s},
                     {"joint", db_->skeleton().names[t.joint]},
                     {"tick", t.tick},
                     {"phase", kPhase[static_cast<int>(t.phase)]},
                     {"leg", t.leg},
                     {"from", t.from_frame},
                     {"to", t.to_frame},
                     {"from_state", state_name(t.from_frame)},
                     {"to_state", state_name(t.to_frame)}});
  }
  return {{"count", fast.size()}, {"by_joint", by_joint}, {"fastest", worst}};
}

nlohmann::json VariantMetrics::report(double captured_p99) const {
  Percentiles err = percentiles(fingertip_error_mm_);
  Percentiles plan = percentiles(plan_ms_);
  Percentiles plan_cpu = percentiles(plan_cpu_ms_);
  std::vector<double> transition_peaks;
  for (const TransitionPeak& t : transitions_) transition_peaks.push_back(t.peak_rad_s);
  Percentiles peaks = percentiles(transition_peaks);
  // Every tick's window, jump or not (weight ramps and gaze turns between jumps count here).
  std::vector<double> windows;
  for (std::size_t i = 0; i + kTransitionWindow < tick_peaks_.size(); ++i)
    windows.push_back(*std::max_element(tick_peaks_.begin() + i, tick_peaks_.begin() + i + kTransitionWindow + 1));
  Percentiles all_windows = percentiles(windows);
  Percentiles reach = percentiles(reach_ratio_);
  double travel = 0;
  for (double t : root_travel_far_m_) travel += t;
  if (!root_travel_far_m_.empty()) travel /= static_cast<double>(root_travel_far_m_.size());
  return {
      {"fingertip_error_mm", {{"median", err.median}, {"p95", err.p95}, {"max", err.max}}},
      {"worst_fingertip_ticks", worst_tips_json()},
      {"reach_ratio", {{"median", reach.median}, {"p95", reach.p95}, {"max", reach.max}}},
      {"overextended_share", pointing_ticks_ ? double(overextended_ticks_) / double(pointing_ticks_) : 0.0},
      {"joint_limit_violations", limit_elbow_ + limit_wrist_ + limit_neck_},
      {"joint_limit_violations_by_joint", {{"elbow", limit_elbow_}, {"wrist", limit_wrist_}, {"neck", limit_neck_}}},
      {"wall_penetrations", wall_penetrations_},
      {"root_travel_far_m", travel},
      {"transition_speed_ratio", captured_p99 > 0 ? peaks.p99 / captured_p99 : 0.0},
      {"speed_ratio_all_ticks", captured_p99 > 0 ? all_windows.p99 / captured_p99 : 0.0},
      {"foot_slide_max_cm", foot_slide_max_m_ * 100.0},
      {"plan_ms", {{"p50", plan.median}, {"p99", plan.p99}}},
      {"plan_cpu_ms", {{"p50", plan_cpu.median}, {"p99", plan_cpu.p99}}},
      {"pointing_ticks", pointing_ticks_},
      {"touching_share", pointing_ticks_ ? double(touching_ticks_) / double(pointing_ticks_) : 0.0},
      {"transitions", transitions_.size()},
      {"transitions_above_captured_p99", transitions_above(captured_p99)},
      {"far_legs", root_travel_far_m_.size()},
  };
}

}  // namespace kiosk::evaluate
