#include "firmware/guide/guide.hpp"

namespace kiosk::firmware {
namespace {

planner::Variant variant_of(const std::string& name) {
  if (name == "ik-only") return planner::Variant::kIkOnly;
  if (name == "no-correction") return planner::Variant::kNoCorrection;
  return planner::Variant::kFull;
}

StateTimings timings_of(const BoardConfig& b) {
  return {b.greet_s, b.select_timeout_s, b.confirm_timeout_s, b.farewell_s};
}

}  // namespace

Result<std::unique_ptr<Guide>> Guide::create(std::unique_ptr<Content>&& content, const BoardConfig& board,
                                             GuideObserver& observer, bool defer_route_tables) {
  auto roles = line_roles(board, content->map.view());
  if (!roles) return roles.error();
  planner::PlayerSettings settings;
  settings.variant = variant_of(board.variant);
  settings.defer_route_tables = defer_route_tables;
  auto player = planner::GuidePlayer::create(content->motion, settings);
  if (!player) return player.error();
  auto view = eval::PlayerView::make(content->motion, **player, settings.visitor_eye_height_m);
  if (!view) return view.error();
  return std::unique_ptr<Guide>(
      new Guide(std::move(content), board, observer, std::move(*roles), std::move(*player), std::move(*view)));
}

Guide::Guide(std::unique_ptr<Content> content, const BoardConfig& board, GuideObserver& observer, LineRoles roles,
             std::unique_ptr<planner::GuidePlayer> player, eval::PlayerView view)
    : content_(std::move(content)),
      observer_(&observer),
      buttons_(board, roles),
      lamps_(board, roles),
      machine_(timings_of(board), static_cast<int>(content_->routes.size())),
      player_(std::move(player)),
      scene_(*content_),
      voice_(*content_),
      view_(std::move(view)) {}

bool Guide::pose_finite() const {
  const planner::TickOutput& out = player_->output();
  for (const auto& p : out.model_positions_m)
    if (!p.allFinite()) return false;
  for (const auto& q : out.model_rotations)
    if (!q.coeffs().allFinite()) return false;
  return out.fingertip_world_m.allFinite();
}

Eigen::Vector3f Guide::visitor_or_default(const VisitorSnapshot& visitor) const {
  return visitor.present ? visitor.position_world() : default_visitor_;
}

void Guide::decide(std::uint64_t tick, StateInputs& in, hal::AudioSink* speaker, std::int64_t now_ns) {
  in.explanation_done = was_explaining_ && !player_->explaining();
  if (in.explanation_done) {
    was_explaining_ = false;
    observer_->route_completed();
  }
  const StateActions& a = machine_.step(in);
  actions_ = &a;
  if (a.stop_route) {
    was_explaining_ = false;
    player_->stop_route();
    voice_.stop(speaker, now_ns);
  }
  if (!a.motion_state.empty()) (void)player_->play_state(a.motion_state);
  if (a.state_changed) observer_->state_entered(tick, machine_.state());
}

void Guide::plan(std::uint64_t tick, const VisitorSnapshot& visitor) {
  if (actions_ && actions_->start_route_to >= 0) {
    const int dest = actions_->start_route_to;
    const planner::RouteExplanation& route = content_->routes[static_cast<std::size_t>(dest)];
    if (!route.segments.segments.empty() &&
        player_->start_route(route.segments.segments, visitor_or_default(visitor))) {
      observer_->route_started(tick, dest, static_cast<int>(route.legs.size()));
      was_explaining_ = true;
      voice_.begin_route();
      trace_.reset();
    }
  }
  player_->plan_ahead();
}

void Guide::pose(const VisitorSnapshot& visitor, std::uint64_t skipped_periods) {
  for (std::uint64_t i = 0; i < skipped_periods; ++i) {
    player_->plan_ahead();
    player_->tick(visitor_or_default(visitor));
    note_trace_progress();
  }
  player_->tick(visitor_or_default(visitor));
  note_trace_progress();
  note_how_it_looks(visitor);
}

// What the visitor sees of the guide: the leg hidden by its body, the torso over the board,
// turned to them or not while it talks between legs and greets.
void Guide::note_how_it_looks(const VisitorSnapshot& visitor) {
  const int dest = machine_.destination();
  const planner::RouteExplanation* route =
      player_->explaining() && dest >= 0 ? &content_->routes[static_cast<std::size_t>(dest)] : nullptr;
  const bool greeting = machine_.state() == GuideState::kGreet;
  if (route == nullptr && !greeting) return;
  const eval::ViewTick t = view_.measure(player_->output(), route, greeting, visitor_or_default(visitor));
  if (t.explaining || t.talking) observer_->guide_seen(t);
}

// While a leg is traced: how far the trace has got, and how far the fingertip is from the leg.
void Guide::note_trace_progress() {
  const int dest = machine_.destination();
  if (!player_->explaining() || dest < 0) return;
  const planner::TickOutput& out = player_->output();
  const planner::RouteExplanation& route = content_->routes[static_cast<std::size_t>(dest)];
  const bool tracing = out.phase == planner::Phase::kTrace;
  trace_.update(route, out.leg, tracing, out.fingertip_world_m);
  if (!tracing || out.leg < 0 || out.leg >= static_cast<int>(route.legs.size())) return;
  observer_->leg_traced(out.leg, 1000.0 * planner::fingertip_distance_m(route, out.leg, out.fingertip_world_m));
}

void Guide::speak(hal::AudioSink* speaker, std::int64_t now_ns) {
  voice_.update(player_->output(), machine_.destination(), player_->explaining(), speaker, now_ns);
}

render::RenderFrame Guide::frame(std::int64_t now_ns, bool listening, bool show_poster, render::CharacterPose& pose) {
  const planner::TickOutput& out = player_->output();
  pose = {out.model_positions_m, out.model_rotations, voice_.mouth_open(now_ns)};
  pose.gaze_target_world = &out.gaze_target_world_m;  // a character's eyes: the visitor or the spot traced
  render::RenderFrame frame;
  frame.character = &pose;
  frame.show_poster = show_poster;
  SceneInputs in{&machine_,
                 &out,
                 &trace_,
                 player_->explaining(),
                 listening,
                 voice_.ready(),
                 voice_.subtitle_leg(),
                 voice_.subtitle(now_ns)};
  frame.overlays = scene_.scene(in);
  return frame;
}

render::RenderFrame Guide::warm_up_frame(bool show_poster, render::CharacterPose& pose) {
  const planner::TickOutput& out = player_->output();
  pose = {out.model_positions_m, out.model_rotations};
  render::RenderFrame frame;
  frame.character = &pose;
  frame.show_poster = show_poster;
  frame.overlays = scene_.everything();
  return frame;
}

}  // namespace kiosk::firmware
