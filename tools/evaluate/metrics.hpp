// What the evaluation measures about a variant's motion, tick by tick (issue 6 and the paper's
// Fig. 2–4 comparison in numbers). Each accumulator sees every tick's output pose.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <span>
#include <vector>

#include "motion/motion_database.hpp"
#include "planner/guide_player.hpp"
#include "planner/route_explanation.hpp"

namespace kiosk::evaluate {

struct Percentiles {
  double median = 0, p95 = 0, p99 = 0, max = 0;
};
Percentiles percentiles(std::vector<double> values);

// Peak joint angular speed of the captured data (rad/s, end sites excluded), taken over the same
// window after a jump that transitions are judged on, p99 over the explain state's natural runs.
double captured_speed_p99(const motion::MotionDatabase& db);

// Feet of the skeleton: joints whose names say foot, ankle or toe (not end sites).
std::vector<int> foot_joints(const Skeleton& skeleton);

class VariantMetrics {
 public:
  VariantMetrics(const motion::MotionDatabase& db, const planner::ArmChain& arm);

  // Call at the start of each route with the player's first output after start_route();
  // `route` (the one being explained) must outlive the route's ticks.
  void begin_route(const planner::GuidePlayer& player, const planner::RouteExplanation& route);
  void add_tick(const planner::GuidePlayer& player);
  // Wall time and this thread's CPU time of one leg's planning.
  void add_plan_seconds(double seconds, double cpu_seconds) {
    plan_ms_.push_back(seconds * 1000.0);
    plan_cpu_ms_.push_back(cpu_seconds * 1000.0);
  }
  nlohmann::json report(double captured_speed_p99) const;

 private:
  void add_pointing(const planner::GuidePlayer& player);
  void add_speed(const planner::TickOutput& out);
  void add_feet(const planner::TickOutput& out);
  void add_root_travel(const planner::GuidePlayer& player);
  void note_worst_tip(const planner::GuidePlayer& player, float reach_ratio);
  nlohmann::json worst_tips_json() const;
  struct WorstTip {
    double error_mm = 0, captured_mm = 0, target_mm = 0;
    float weight = 0, shoulder_to_target_m = 0, reach_m = 0, reach_ratio = 0;
    int leg = -1, ticks_since_jump = 0;
    std::uint32_t frame = 0;
  };
  std::vector<WorstTip> worst_tips_;  // the largest errors, largest first

  const motion::MotionDatabase* db_;
  const planner::RouteExplanation* route_ = nullptr;
  planner::ArmChain arm_;
  std::vector<int> feet_;
  int head_ = -1, chest_ = 0;
  std::vector<double> reach_ratio_, fingertip_error_mm_, plan_ms_, plan_cpu_ms_, root_travel_far_m_;
  std::vector<double> tick_peaks_;  // peak joint speed of every tick
  std::size_t pointing_ticks_ = 0, touching_ticks_ = 0, overextended_ticks_ = 0;
  std::size_t wall_penetrations_ = 0, limit_elbow_ = 0, limit_wrist_ = 0, limit_neck_ = 0;
  double foot_slide_max_m_ = 0;
  // Speed at transitions: the peak over the ticks after each jump, and where it was (which
  // joint, how many ticks after the jump, between which frames in which phase).
  struct TransitionPeak {
    double peak_rad_s = 0;
    int joint = -1, tick = 0, leg = -1;
    std::uint32_t from_frame = 0, to_frame = 0;
    planner::Phase phase = planner::Phase::kIdle;
  };
  void finish_transition();
  nlohmann::json transitions_above(double captured_p99) const;
  std::vector<TransitionPeak> transitions_;
  TransitionPeak current_;
  std::uint32_t last_frame_ = 0;
  std::vector<Eigen::Quaternionf> last_local_;
  bool have_last_ = false;
  int ticks_since_jump_ = 1 << 20;
  // Feet: where each foot was planted, and whether it is.
  std::vector<Eigen::Vector3f> plant_position_, last_foot_;
  std::vector<bool> planted_;
  // Root travel toward far legs.
  Eigen::Vector3f route_start_root_ = Eigen::Vector3f::Zero();
  Eigen::Vector3f route_start_shoulder_ = Eigen::Vector3f::Zero();
  int travel_leg_ = -1;
};

}  // namespace kiosk::evaluate
