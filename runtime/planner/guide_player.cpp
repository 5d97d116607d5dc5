#include "planner/guide_player.hpp"

#include "planner/nearest_pose.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <iterator>
#include <limits>
#include <string>

#include "core/random.hpp"
#include "planner/arm_ik.hpp"

namespace kiosk::planner {

namespace {
// The trunk turns to the visitor only with the captured fingertip at least this far off the board.
constexpr float kTrunkTurnHandOffBoardM = 0.12f;
}  // namespace

namespace {

// One-shot gestures: entered at the start of a captured run, so they are seen from the start.
constexpr std::string_view kGestureStates[] = {"greet", "farewell"};

bool is_gesture(std::string_view state_name) {
  return std::find(std::begin(kGestureStates), std::end(kGestureStates), state_name) != std::end(kGestureStates);
}

bool is_foot(const std::string& joint_name) {
  std::string lower = joint_name;
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const char* word : {"foot", "ankle", "toe"})
    if (lower.find(word) != std::string::npos) return true;
  return false;
}

// The idle state's graph when the data has one, else the explain state's.
std::uint32_t pick_idle_state(const motion::MotionDatabase& db) {
  for (const char* name : {"idle", "listen"})
    if (auto s = db.find_state(name); s && !s->graph_frames.empty()) return s->index;
  if (auto s = db.explain_state()) return s->index;
  return 0;
}

// ik-only's standing pose: of the idle graph's frames, the one with the hand lowest (hanging).
std::uint32_t pick_neutral_frame(const motion::MotionDatabase& db, std::uint32_t idle_state) {
  auto frames = db.state(idle_state).graph_frames;
  std::uint32_t best = frames.empty() ? 0 : frames.front();
  float lowest = std::numeric_limits<float>::infinity();
  for (std::uint32_t f : frames)
    if (db.fingertip_board_m()[f].y < lowest) {
      lowest = db.fingertip_board_m()[f].y;
      best = f;
    }
  return best;
}

}  // namespace

GuidePlayer::GuidePlayer(const motion::MotionDatabase& db, PlayerSettings settings)
    : db_(&db),
      settings_(settings),
      corrector_(settings.correction),
      dt_s_(1.0f / db.fps()),
      board_lower_edge_m_(db.board().lower_edge_m),
      rng_(settings.seed) {
  std::size_t n = static_cast<std::size_t>(db.joint_count());
  local_.assign(n, Eigen::Quaternionf::Identity());
  last_local_ = scratch_ = captured_local_ = last_captured_local_ = corrected_local_ = last_corrected_local_ = local_;
  model_rotations_ = local_;
  last_angular_velocity_.assign(n, Eigen::Vector3f::Zero());
  dest_angular_velocity_ = last_angular_velocity_;
  model_positions_ = last_angular_velocity_;
  timeline_.reserve(settings.timeline_capacity);
  inertializer_.reset(db.joint_count());
  inertializer_.set_speed_limit(settings.blend_max_speed_rad_s, settings.max_halflife_s);
  gaze_.init(db, settings.gaze);
  idle_state_ = pick_idle_state(db);
  set_state_ = idle_state_;
  neutral_frame_ = pick_neutral_frame(db, idle_state_);
  if (!settings.defer_route_tables) prepare_routes();
  for (std::uint32_t state = 0; state < db.state_count(); ++state) {
    auto frames = db.state(state).graph_frames;
    std::vector<std::uint32_t> run_starts;
    for (std::uint32_t f : frames)
      if (starts_run(f, state)) run_starts.push_back(f);
    nearest_.emplace_back(db, frames);
    nearest_run_starts_.emplace_back(db, run_starts);
  }
}

Result<std::unique_ptr<GuidePlayer>> GuidePlayer::create(const motion::MotionDatabase& db, PlayerSettings settings) {
  if (db.frame_count() == 0) return make_error(db.name() + ": no frames");
  if (!db.explain_state() || db.explain_state()->graph_frames.empty())
    return make_error(db.name() + ": no explain state with a motion graph: nothing to explain a route with");
  auto chain = find_arm_chain(db.skeleton(), db.fingertip_joint());
  if (!chain) return make_error(db.name() + ": " + chain.error().message);
  std::unique_ptr<GuidePlayer> player(new GuidePlayer(db, settings));
  player->arm_ = *chain;
  // The corrected arm blends at the set halflife: the IK puts both sides of a jump on the
  // target, and a slower arm blend would carry the fingertip off the leg.
  if (settings.variant != Variant::kNoCorrection)
    for (int k = 0; k < chain->count; ++k) player->inertializer_.keep_halflife(chain->joints[k]);
  // So do the legs and the hips: a planted foot must not slide while the root's offset decays.
  const Skeleton& s = db.skeleton();
  for (int j = 0; j < s.joint_count(); ++j)
    if (is_foot(s.names[j]))
      for (int k = j; k >= 0; k = s.parents[k]) player->inertializer_.keep_halflife(k);
  if (auto neck = s.find("Neck")) player->inertializer_.keep_halflife(*neck);
  return player;
}

void GuidePlayer::prepare_routes() {
  if (!planner_) planner_ = std::make_unique<LegPlanner>(*db_, settings_.variant, settings_.plan);
}

Eigen::Vector3f GuidePlayer::board_to_world(const Eigen::Vector3f& uvn) const {
  return {uvn.x(), uvn.y() + board_lower_edge_m_, uvn.z()};
}

Eigen::Vector3f GuidePlayer::world_to_board(const Eigen::Vector3f& world) const {
  return {world.x(), world.y() - board_lower_edge_m_, world.z()};
}

Status GuidePlayer::start_route(std::span<const BoardSegment> legs, const Eigen::Vector3f& visitor_world) {
  if (!planner_) return make_error("planner: the route tables are not built yet (prepare_routes)");
  if (legs.empty()) return make_error("planner: the route has no legs");
  if (!visitor_world.allFinite()) return make_error("planner: the visitor position is not finite");
  std::uint32_t from = have_previous_ ? previous_frame_ : neutral_frame_;
  bool in_explain = db_->in_graph(from) && db_->frame_states()[from] == db_->explain_state()->index;
  if (settings_.variant != Variant::kIkOnly && !in_explain) from = nearest_explain_frame(from);
  if (Status s = planner_->begin(legs, visitor_world, from, neutral_frame_); !s) return s;
  timeline_.clear();
  cursor_ = 0;
  corrector_.reset();
  visitor_world_ = visitor_world;
  // The first entry is the frame planning starts from: a jump into explain when it differs.
  timeline_.push_back({from, 0, Phase::kApproach, 0.0f});
  planner_->plan_next(timeline_);
  explaining_ = true;
  return {};
}

void GuidePlayer::stop_route() {
  timeline_.clear();
  cursor_ = 0;
  explaining_ = false;
}

void GuidePlayer::plan_ahead() {
  // Keep at least two seconds planned beyond the cursor.
  if (explaining_ && !planner_->done() && timeline_.size() - cursor_ < static_cast<std::size_t>(2 * db_->fps()))
    planner_->plan_next(timeline_);
}

Status GuidePlayer::play_state(std::string_view state_name) {
  auto state = db_->find_state(state_name);
  if (!state) return make_error(db_->name() + ": no state \"" + std::string(state_name) + "\" to play");
  if (state->graph_frames.empty())
    return make_error(db_->name() + ": state \"" + std::string(state_name) + "\" has no motion graph to play");
  set_state_ = state->index;
  return {};
}

std::string_view GuidePlayer::current_state() const {
  std::uint32_t frame = have_previous_ ? previous_frame_ : neutral_frame_;
  std::uint32_t state = db_->frame_states()[frame];
  return state < db_->state_count() ? db_->state(state).name : std::string_view{};
}

// The first frame of a captured run of `state`: the frame before it does not lead into it.
bool GuidePlayer::starts_run(std::uint32_t frame, std::uint32_t state) const {
  if (frame == 0) return true;
  return db_->frame_states()[frame - 1] != state || db_->next_frame(frame - 1) != frame;
}

// The frame of `state`'s graph nearest to `frame` (of the runs' first frames only, when asked
// and there are any).
std::uint32_t GuidePlayer::nearest_frame(std::uint32_t frame, std::uint32_t state, bool run_starts_only) const {
  const NearestPose& starts = nearest_run_starts_[state];
  return run_starts_only && !starts.empty() ? starts.find(frame) : nearest_[state].find(frame);
}

std::uint32_t GuidePlayer::nearest_explain_frame(std::uint32_t frame) const {
  return nearest_frame(frame, db_->explain_state()->index, false);
}

// Where the guide enters `state` coming from `frame`.
std::uint32_t GuidePlayer::entry_frame(std::uint32_t frame, std::uint32_t state) const {
  return nearest_frame(frame, state, is_gesture(db_->state(state).name));
}

// One step of a walk on `frame`'s own graph: play on; at the end of a run, or now and then,
// take one of the transitions.
std::uint32_t GuidePlayer::walk(std::uint32_t frame) {
  auto jumps = db_->transitions(frame);
  auto next = db_->next_frame(frame);
  if (!jumps.empty() && (!next || splitmix64_next(rng_) % 60 == 0))
    return jumps[splitmix64_next(rng_) % jumps.size()].to_frame;
  return next ? *next : frame;
}

// No route: walk the set state's graph. Coming from another state, first play on in that
// state's graph until the hand is away from the board, then enter the set state: the hand
// never drops from the board in a blend.
std::uint32_t GuidePlayer::state_next(std::uint32_t frame) {
  bool in_graph = db_->in_graph(frame);
  if (in_graph && db_->frame_states()[frame] == set_state_) return walk(frame);
  bool hand_at_board = db_->fingertip_board_m()[frame].z < settings_.correction.away_m;
  if (in_graph && hand_at_board) return walk(frame);
  return entry_frame(frame, set_state_);
}

TimelineEntry GuidePlayer::next_entry() {
  if (explaining_ && cursor_ < timeline_.size()) return timeline_[cursor_++];
  if (explaining_ && planner_->done()) explaining_ = false;
  if (explaining_) {
    // Planning fell behind (it should not): hold the last planned frame.
    TimelineEntry hold = timeline_.empty() ? TimelineEntry{} : timeline_.back();
    return hold;
  }
  std::uint32_t from = have_previous_ ? previous_frame_ : neutral_frame_;
  return {have_previous_ ? state_next(from) : from, -1, Phase::kIdle, 0.0f};
}

void GuidePlayer::begin_blend(std::uint32_t frame, float halflife_s) {
  // The destination's velocity from the frame before it, when that one leads into it.
  std::fill(dest_angular_velocity_.begin(), dest_angular_velocity_.end(), Eigen::Vector3f::Zero());
  Eigen::Vector3f dest_root_velocity = Eigen::Vector3f::Zero();
  if (frame > 0 && db_->next_frame(frame - 1) == frame) {
    PoseView before = db_->decode_pose(frame - 1, scratch_);
    PoseView now = db_->decode_pose(frame, captured_local_);
    for (std::size_t j = 0; j < local_.size(); ++j)
      dest_angular_velocity_[j] = quat_to_rotation_vector(captured_local_[j] * scratch_[j].conjugate()) / dt_s_;
    dest_root_velocity = now.root_position - before.root_position;
    dest_root_velocity /= dt_s_;
  }
  inertializer_.begin(
      {last_root_ + last_root_velocity_ * dt_s_, last_root_velocity_, last_local_, last_angular_velocity_},
      {root_, dest_root_velocity, local_, dest_angular_velocity_});
  inertializer_.set_halflife(halflife_s);
}

void GuidePlayer::forward_kinematics() {
  local_to_model(db_->skeleton(), {root_, local_}, model_positions_, model_rotations_);
}

void GuidePlayer::correct_fingertip(const TimelineEntry& entry) {
  const BoardSegment* leg = entry.leg >= 0 && explaining_ ? &planner_->legs()[entry.leg] : nullptr;
  const Eigen::Vector3f captured = out_.captured_fingertip_world_m;
  CorrectionGoal goal = corrector_.update(settings_.variant, entry, leg, world_to_board(captured), dt_s_);
  out_.target_world_m = board_to_world(goal.target_uvn);
  out_.correction_weight = goal.weight;
  ik_goal_valid_ = false;
  if (settings_.variant == Variant::kNoCorrection) return;
  ArmIkJob job = arm_job(out_.target_world_m, goal.weight);
  job.run();
  ik_goal_world_ = job.goal_m;
  ik_goal_valid_ = goal.weight > 0;
}

ArmIkJob GuidePlayer::arm_job(const Eigen::Vector3f& target_world, float weight) {
  ArmIkJob job;
  job.skeleton = &db_->skeleton();
  job.chain = &arm_;
  int top = db_->skeleton().parents[arm_.joints[0]];
  job.chain_parent_position_m = model_positions_[top];
  job.chain_parent_rotation = model_rotations_[top];
  job.target_m = target_world;
  job.weight = weight;
  job.wall_min_z_m = settings_.correction.wall_min_z_m;
  job.local_rotations = local_;
  return job;
}

void GuidePlayer::turn_head(const TimelineEntry& entry, const Eigen::Vector3f& visitor_world, bool jumped) {
  Eigen::Vector3f visitor_eyes(visitor_world.x(), settings_.visitor_eye_height_m, visitor_world.z());
  bool pointing = entry.phase == Phase::kTrace;
  out_.gaze_target_world_m = pointing ? out_.target_world_m : visitor_eyes;
  // Looks at the visitor between legs and when idle; at the spot while tracing.
  gaze_.apply(out_.gaze_target_world_m, dt_s_, local_, model_positions_, model_rotations_, jumped, !pointing);
}

void GuidePlayer::tick(const Eigen::Vector3f& visitor_world_in) {
  Eigen::Vector3f visitor_world = visitor_world_in.allFinite() ? visitor_world_in : visitor_world_;
  visitor_world_ = visitor_world;
  TimelineEntry entry = next_entry();
  bool jump = have_previous_ && entry.frame != previous_frame_ && db_->next_frame(previous_frame_) != entry.frame;
  PoseView pose = db_->decode_pose(entry.frame, local_);
  root_ = pose.root_position;
  std::copy(local_.begin(), local_.end(), captured_local_.begin());

  forward_kinematics();
  // The captured fingertip, before any turn of the trunk: the correction's weight and progress
  // follow the captured hand.
  out_.captured_fingertip_world_m = model_positions_[arm_.fingertip];
  // Toward the visitor while not tracing (between legs, greeting, idle): the trunk first, so the
  // arm's IK aims from the turned chest.
  const Eigen::Vector3f visitor_eyes(visitor_world.x(), settings_.visitor_eye_height_m, visitor_world.z());
  // Only while the captured hand is lifted off the board: turned during the reach to the board,
  // the trunk came back while the trace began, and the arm's IK made up for it at the shoulder
  // (the transition speed peaks of issue 22's first step).
  const bool hand_lifted = out_.captured_fingertip_world_m.z() >= kTrunkTurnHandOffBoardM;
  if (gaze_.turn_trunk(visitor_eyes, dt_s_, local_, model_positions_, model_rotations_,
                       entry.phase != Phase::kTrace && hand_lifted))
    forward_kinematics();
  correct_fingertip(entry);
  forward_kinematics();
  turn_head(entry, visitor_world, jump);
  std::copy(local_.begin(), local_.end(), corrected_local_.begin());
  if (!jump && have_previous_) blend_correction_steps();
  // Blending comes last, over the corrected pose: whatever jumps at a transition (the frame,
  // and the IK's answer for the new frame) starts from where the output was.
  if (jump) {
    bool state_change = db_->frame_states()[entry.frame] != db_->frame_states()[previous_frame_];
    begin_blend(entry.frame, state_change ? settings_.state_change_halflife_s : settings_.transition_halflife_s);
    // Both sides of the jump have the fingertip on the leg, but the blend between two arm
    // configurations does not: aim the blended arm again while the offset decays.
    if (entry.phase == Phase::kTrace && settings_.jump_reaim_s > 0)
      reaim_ticks_left_ = std::max(reaim_ticks_left_, static_cast<int>(std::lround(settings_.jump_reaim_s / dt_s_)));
  }
  inertializer_.apply(dt_s_, root_, local_);
  forward_kinematics();
  if (inertializer_.active() && gaze_.keep_head_in_range(local_, model_rotations_)) forward_kinematics();
  reaim_carried_arm();
  keep_arm_out_of_wall();
  remember_output();
  std::copy(captured_local_.begin(), captured_local_.end(), last_captured_local_.begin());
  std::copy(corrected_local_.begin(), corrected_local_.end(), last_corrected_local_.begin());

  previous_frame_ = entry.frame;
  have_previous_ = true;
  out_.frame = entry.frame;
  out_.phase = explaining_ ? entry.phase : Phase::kIdle;
  out_.leg = explaining_ ? entry.leg : -1;
  out_.jumped = jump;
  out_.root_position_m = root_;
  out_.local_rotations = local_;
  out_.model_positions_m = model_positions_;
  out_.model_rotations = model_rotations_;
  out_.fingertip_world_m = model_positions_[arm_.fingertip];
}

// Playing on (no jump), the corrected pose (IK, gaze) should turn each joint about as the
// capture does; what the corrections add beyond max_added_speed_rad_s in one tick is a jump of
// theirs (an IK switching solutions near a straight arm): it goes into the blend's offset, so
// the output carries on from where it was and settles on the new solution as after a jump.
void GuidePlayer::blend_correction_steps() {
  const float limit = settings_.max_added_speed_rad_s * dt_s_;
  if (!(limit > 0)) return;
  const auto& end_site = db_->skeleton().is_end_site;
  for (std::size_t j = 0; j < local_.size(); ++j) {
    if (end_site[j]) continue;
    Eigen::Quaternionf step = corrected_local_[j] * last_corrected_local_[j].conjugate();
    float corrected_step = quat_to_rotation_vector(step).norm();
    float captured_step = quat_to_rotation_vector(captured_local_[j] * last_captured_local_[j].conjugate()).norm();
    if (corrected_step - captured_step <= limit) continue;
    inertializer_.carry_step(static_cast<int>(j), step);
    for (int k = 0; k < arm_.count; ++k)
      if (arm_.joints[k] == static_cast<int>(j))
        reaim_ticks_left_ = static_cast<int>(std::lround(settings_.carried_reaim_s / dt_s_));
  }
}

// The carried offset holds the arm near where it was, off the IK's new answer; from there the
// IK reaches the tick's goal again, staying on that side (an IK from near a pose ends near it).
void GuidePlayer::reaim_carried_arm() {
  if (reaim_ticks_left_ <= 0) return;
  --reaim_ticks_left_;
  if (!ik_goal_valid_) return;
  ArmIkJob job = arm_job(ik_goal_world_, 1.0f);
  job.run();
  forward_kinematics();
}

// Velocities of the output, for the next blend's source.
void GuidePlayer::remember_output() {
  if (have_previous_) {
    last_root_velocity_ = (root_ - last_root_) / dt_s_;
    for (std::size_t j = 0; j < local_.size(); ++j)
      last_angular_velocity_[j] = quat_to_rotation_vector(local_[j] * last_local_[j].conjugate()) / dt_s_;
  }
  last_root_ = root_;
  std::copy(local_.begin(), local_.end(), last_local_.begin());
}

// A blend may carry the hand into the wall for a few ticks; push it straight back out.
void GuidePlayer::keep_arm_out_of_wall() {
  bool behind = model_positions_[arm_.fingertip].z() < settings_.correction.wall_min_z_m;
  for (int k = 1; k < arm_.count; ++k) behind = behind || model_positions_[arm_.joints[k]].z() < 0.0f;
  if (!behind) return;
  ArmIkJob job = arm_job(model_positions_[arm_.fingertip], 0.0f);
  job.run();
  forward_kinematics();
}

}  // namespace kiosk::planner
