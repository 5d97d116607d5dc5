#include "route_playback.hpp"

#include <algorithm>
#include <memory>
#include <string>

namespace kiosk::preview {
namespace {

// Follows one player's output from tick to tick: which leg it is on, how many are done, and
// the furthest the fingertip has got along the leg while tracing it (the revealed line never
// shrinks back when the finger lifts).
class TraceTracker {
 public:
  explicit TraceTracker(std::span<const map::Leg> legs) : legs_(legs) {}

  void update(const planner::TickOutput& out, bool explaining, PlayedTick& t) {
    if (out.leg >= 0 && out.leg != leg_) {
      legs_done_ = std::max(legs_done_, out.leg);
      leg_ = out.leg, progress_ = 0;
    }
    if (explaining && out.phase == planner::Phase::kTrace && leg_ >= 0 && leg_ < int(legs_.size()))
      progress_ = std::max(progress_, planner::progress_along(legs_[leg_], out.fingertip_world_m));
    t.leg = leg_, t.legs_done = legs_done_, t.leg_progress = progress_;
  }

 private:
  std::span<const map::Leg> legs_;
  int leg_ = -1, legs_done_ = 0;
  float progress_ = 0;
};

struct Lane {
  std::unique_ptr<planner::GuidePlayer> player;
  TraceTracker tracker;
  PlayedVariant played;
};

void record(Lane& lane, std::span<const map::Leg> legs) {
  const planner::GuidePlayer& p = *lane.player;
  const planner::TickOutput& out = p.output();
  PlayedTick t;
  t.positions_m.assign(out.model_positions_m.begin(), out.model_positions_m.end());
  t.rotations.assign(out.model_rotations.begin(), out.model_rotations.end());
  t.phase = out.phase, t.explaining = p.explaining();
  t.fingertip_m = out.fingertip_world_m, t.target_m = out.target_world_m;
  lane.tracker.update(out, p.explaining(), t);
  if (t.explaining) ++lane.played.explain_ticks;
  if (out.jumped) ++lane.played.jumps;
  if (t.explaining && t.phase == planner::Phase::kTrace && t.leg >= 0 && t.leg < int(legs.size())) {
    ++lane.played.trace_ticks;
    lane.played.trace_distance_sum_m += planner::distance_to_leg(legs[t.leg], t.fingertip_m);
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
    lanes.push_back({std::move(*player), TraceTracker(content.legs), PlayedVariant{v, {}, 0, 0}});
  }
  Playback out;
  out.fps = content.motion.fps();
  bind_pose(*lanes.front().player, out);

  auto tick_all = [&](bool plan) {
    for (Lane& lane : lanes) {
      if (plan) lane.player->plan_ahead();
      lane.player->tick(visitor);
      record(lane, content.legs);
    }
  };
  for (int i = 0; i < options.idle_before_ticks; ++i) tick_all(false);
  for (Lane& lane : lanes)
    if (Status s = lane.player->start_route(content.segments.segments, visitor); !s)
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
