// The guide's motion, one tick at a time: plays the planned timeline (or, when there is no
// route, a walk on the graph of the behaviour state set by play_state(): idle by default),
// blends jumps by inertialisation, corrects the fingertip onto the leg by IK, turns the head,
// and hands out the final pose. Everything is allocated in create(); play_state(),
// start_route(), plan_ahead() and tick() allocate nothing (but for the text of an error).
//
//   auto player = GuidePlayer::create(db, settings);
//   player->play_state("greet");                  // a visitor arrived
//   player->start_route(legs, visitor);           // plans the first leg, from any state
//   every tick: player->plan_ahead(); player->tick(visitor); use player->output()
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include "core/result.hpp"
#include "motion/motion_database.hpp"
#include "planner/arm_chain.hpp"
#include "planner/arm_ik.hpp"
#include "planner/correction.hpp"
#include "planner/gaze.hpp"
#include "planner/inertializer.hpp"
#include "planner/leg_planner.hpp"
#include "planner/nearest_pose.hpp"
#include "planner/timeline.hpp"
#include "planner/variant.hpp"

namespace kiosk::planner {

struct PlayerSettings {
  Variant variant = Variant::kFull;
  LegPlanSettings plan;
  CorrectionSettings correction;
  GazeSettings gaze;
  float transition_halflife_s = 0.08f;
  float state_change_halflife_s = 0.2f;
  // A joint with a large offset at a jump decays more slowly (Inertializer::set_speed_limit).
  float blend_max_speed_rad_s = 3.0f;
  float max_halflife_s = 0.3f;
  // Between jumps, a joint that the tick's corrections (arm IK, gaze, the head's range) turn
  // this much faster than the captured motion turns it has jumped: the step is blended like a
  // transition (an IK near a straight arm can switch solutions from one tick to the next).
  float max_added_speed_rad_s = 4.5f;
  // While an arm's step so carried decays, the arm is aimed again from the blended pose at the
  // tick's IK goal, for this long: the fingertip stays on the leg while the arm moves over.
  float carried_reaim_s = 0.5f;
  // After a jump while tracing, the blended arm is aimed again at the IK goal for this long.
  // Off by default: 0.4 s took the fingertip p95 from 7.7 to 3.8 mm (seed 1) but the transition
  // speed ratio from 1.19 to 1.44 (the arm no longer blends), and the max stayed 160 mm on the
  // seed-7 capture (evaluate --jump-reaim).
  float jump_reaim_s = 0.0f;
  float visitor_eye_height_m = 1.55f;  // where the guide looks when it looks at the visitor
  std::size_t timeline_capacity = 64 * 2 * 30 * 30;
  std::uint64_t seed = 1;  // the idle walk's choices
  // The leg planner's tables (pose query, graph search: most of create()'s time) wait for
  // prepare_routes(), so that a box draws its first frame (attract needs none of them) sooner.
  bool defer_route_tables = false;
};

// The pose of this tick and what it was made for. Spans point into the player.
struct TickOutput {
  std::uint32_t frame = 0;
  Phase phase = Phase::kIdle;
  int leg = -1;
  bool jumped = false;  // this tick started a transition blend
  Eigen::Vector3f root_position_m = Eigen::Vector3f::Zero();
  std::span<const Eigen::Quaternionf> local_rotations;
  std::span<const Eigen::Vector3f> model_positions_m;  // world frame
  std::span<const Eigen::Quaternionf> model_rotations;
  Eigen::Vector3f fingertip_world_m = Eigen::Vector3f::Zero();
  Eigen::Vector3f captured_fingertip_world_m = Eigen::Vector3f::Zero();  // before correction
  Eigen::Vector3f target_world_m = Eigen::Vector3f::Zero();
  float correction_weight = 0;
  Eigen::Vector3f gaze_target_world_m = Eigen::Vector3f::Zero();
};

class GuidePlayer {
 public:
  static Result<std::unique_ptr<GuidePlayer>> create(const motion::MotionDatabase& db, PlayerSettings settings = {});

  // Builds the leg planner's tables when create() deferred them; does nothing after the first
  // call. Not on the tick: it allocates (about 80 ms for the default content).
  void prepare_routes();
  bool routes_ready() const { return planner_ != nullptr; }
  // Legs in the board frame. Refuses a route while the tables wait for prepare_routes(), an empty route and a visitor
  // position that is not finite (the caller falls back to a default position; see firmware).
  Status start_route(std::span<const BoardSegment> legs, const Eigen::Vector3f& visitor_world);
  // Plans at most one more leg, when the timeline runs short. Call once per tick.
  void plan_ahead();
  void tick(const Eigen::Vector3f& visitor_world);
  // Drops the route; the guide returns to the state set by play_state().
  void stop_route();
  // The behaviour state played when no route is: "idle" (attract), "greet", "listen",
  // "farewell", ... (the motion blob's states). Entering it, the guide plays on until its hand
  // is off the board, then goes to the nearest frame of the state's graph (for the one-shot
  // gestures greet and farewell: the nearest first frame of a captured run, so the gesture is
  // seen from its start), blended with state_change_halflife_s, and walks that graph. During a
  // route it only sets the state the guide goes back to when the route ends. Setting the state
  // already set changes nothing. An unknown state, or one without a motion graph, is an error
  // naming it, and the player keeps what it plays.
  Status play_state(std::string_view state_name);
  // The name of the state of the frame playing now (the explain state during a route, the set
  // state once it has been entered).
  std::string_view current_state() const;
  // The state set by play_state() (idle until then).
  std::string_view set_state() const { return db_->state(set_state_).name; }

  bool explaining() const { return explaining_; }
  std::size_t planned_legs() const { return planner_ ? planner_->planned_legs() : 0; }
  std::span<const BoardSegment> legs() const { return planner_ ? planner_->legs() : std::span<const BoardSegment>{}; }
  const TickOutput& output() const { return out_; }
  const ArmChain& arm() const { return arm_; }
  std::uint32_t neutral_frame() const { return neutral_frame_; }
  const motion::MotionDatabase& database() const { return *db_; }

 private:
  GuidePlayer(const motion::MotionDatabase& db, PlayerSettings settings);
  TimelineEntry next_entry();
  std::uint32_t state_next(std::uint32_t frame);
  std::uint32_t entry_frame(std::uint32_t frame, std::uint32_t state) const;
  std::uint32_t nearest_explain_frame(std::uint32_t frame) const;
  std::uint32_t nearest_frame(std::uint32_t frame, std::uint32_t state, bool run_starts_only) const;
  bool starts_run(std::uint32_t frame, std::uint32_t state) const;
  std::uint32_t walk(std::uint32_t frame);
  void begin_blend(std::uint32_t frame, float halflife_s);
  void correct_fingertip(const TimelineEntry& entry);
  void turn_head(const TimelineEntry& entry, const Eigen::Vector3f& visitor_world, bool jumped);
  void forward_kinematics();
  void remember_output();
  void keep_arm_out_of_wall();
  void blend_correction_steps();
  void reaim_carried_arm();
  ArmIkJob arm_job(const Eigen::Vector3f& target_world, float weight);
  Eigen::Vector3f board_to_world(const Eigen::Vector3f& uvn) const;
  Eigen::Vector3f world_to_board(const Eigen::Vector3f& world) const;

  const motion::MotionDatabase* db_;
  PlayerSettings settings_;
  std::unique_ptr<LegPlanner> planner_;  // null until prepare_routes() when deferred
  FingertipCorrector corrector_;
  Inertializer inertializer_;
  Gaze gaze_;
  ArmChain arm_;
  float dt_s_;
  float board_lower_edge_m_;
  std::uint32_t idle_state_ = 0;
  std::vector<NearestPose> nearest_;             // per state: its graph's frames
  std::vector<NearestPose> nearest_run_starts_;  // per state: the first frames of its captured runs
  std::uint32_t set_state_ = 0;                  // what plays when no route does
  std::uint32_t neutral_frame_ = 0;
  std::uint64_t rng_;

  std::vector<TimelineEntry> timeline_;
  std::size_t cursor_ = 0;
  bool explaining_ = false;
  bool have_previous_ = false;
  Eigen::Vector3f ik_goal_world_ = Eigen::Vector3f::Zero();  // this tick's arm IK goal
  bool ik_goal_valid_ = false;
  int reaim_ticks_left_ = 0;
  std::uint32_t previous_frame_ = 0;
  Eigen::Vector3f visitor_world_ = Eigen::Vector3f::Zero();

  // Pose buffers: the output of this and the last tick give the source of a blend.
  Eigen::Vector3f root_ = Eigen::Vector3f::Zero();
  Eigen::Vector3f last_root_ = Eigen::Vector3f::Zero();
  Eigen::Vector3f last_root_velocity_ = Eigen::Vector3f::Zero();
  std::vector<Eigen::Quaternionf> local_, last_local_, scratch_, captured_local_, last_captured_local_,
      corrected_local_, last_corrected_local_;
  std::vector<Eigen::Vector3f> last_angular_velocity_, dest_angular_velocity_;
  std::vector<Eigen::Vector3f> model_positions_;
  std::vector<Eigen::Quaternionf> model_rotations_;
  TickOutput out_;
};

}  // namespace kiosk::planner
