#include "route_playback.hpp"

#include <algorithm>
#include <memory>
#include <string>

namespace kiosk::preview {
namespace {

struct Lane {
  std::unique_ptr<planner::GuidePlayer> player;
  planner::TraceProgress trace;
  PlayedVariant played;
};

void record(Lane& lane, const planner::RouteExplanation& route) {
  const planner::GuidePlayer& p = *lane.player;
  const planner::TickOutput& out = p.output();
  PlayedTick t;
  t.positions_m.assign(out.model_positions_m.begin(), out.model_positions_m.end());
  t.rotations.assign(out.model_rotations.begin(), out.model_rotations.end());
  t.phase = out.phase, t.explaining = p.explaining();
  t.fingertip_m = out.fingertip_world_m, t.target_m = out.target_world_m;
  const bool tracing = t.explaining && t.phase == planner::Phase::kTrace;
  lane.trace.update(route, out.leg, tracing, out.fingertip_world_m);
  t.trace = lane.trace;
  t.leg = lane.trace.leg();
  if (t.explaining) ++lane.played.explain_ticks;
  if (out.jumped) ++lane.played.jumps;
  if (tracing && t.leg >= 0 && t.leg < int(route.legs.size())) {
    ++lane.played.trace_ticks;
    lane.played.trace_distance_sum_m += planner::fingertip_distance_m(route, t.leg, t.fingertip_m);
  }
  lane.played.ticks.push_back(std::move(t));
}

// The neutral frame, standing at the origin: the mannequin is built in it.
void bind_pose(const planner::GuidePlayer& player, Playback& out) {
  const motion::MotionDatabase& db = player.database();
  std::vector<Eigen::Quaternionf> scratch(db.joint_count());
  out.bind_positions_m.resize(db.joint_count());
  out.bind_rotations.resize(db.joint_count());
  db.decode_model_pose(player.neutral_frame(), scratch, out.bind_positions_m, out.bind_rotations);
  const Eigen::Vector3f root(out.bind_positions_m[0].x(), 0, out.bind_positions_m[0].z());
  for (auto& p : out.bind_positions_m) p -= root;
}

}  // namespace

Result<Playback> play_route(const RouteContent& content, std::span<const planner::Variant> variants,
                            const Eigen::Vector3f& visitor, const PlaybackOptions& options) {
  std::vector<Lane> lanes;
  for (planner::Variant v : variants) {
    planner::PlayerSettings settings;
    settings.variant = v;
    auto player = planner::GuidePlayer::create(content.motion, settings);
    if (!player) return make_error(std::string(planner::variant_name(v)) + ": " + player.error().message);
    lanes.push_back({std::move(*player), {}, PlayedVariant{v, {}, 0, 0}});
  }
  Playback out;
  out.fps = content.motion.fps();
  bind_pose(*lanes.front().player, out);

  auto tick_all = [&](bool plan) {
    for (Lane& lane : lanes) {
      if (plan) lane.player->plan_ahead();
      lane.player->tick(visitor);
      record(lane, content.route);
    }
  };
  for (int i = 0; i < options.idle_before_ticks; ++i) tick_all(false);
  for (Lane& lane : lanes)
    if (Status s = lane.player->start_route(content.route.segments.segments, visitor); !s)
      return make_error(std::string(planner::variant_name(lane.played.variant)) + ": " + s.error().message);
  const int cap = static_cast<int>(options.max_explain_s * out.fps);
  auto any_explaining = [&] {
    return std::any_of(lanes.begin(), lanes.end(), [](const Lane& l) { return l.player->explaining(); });
  };
  for (int i = 0; i < cap && any_explaining(); ++i) tick_all(true);
  for (int i = 0; i < options.idle_after_ticks; ++i) tick_all(false);
  for (Lane& lane : lanes) out.variants.push_back(std::move(lane.played));
  return out;
}

}  // namespace kiosk::preview
