#include "planner/leg_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace kiosk::planner {

LegPlanner::LegPlanner(const motion::MotionDatabase& db, Variant variant, LegPlanSettings settings)
    : db_(&db), variant_(variant), settings_(settings), query_(db, settings.query), search_(db, settings.search) {
  legs_.reserve(settings.max_legs);
  path_.reserve(settings.max_path_frames);
  if (variant_ != Variant::kIkOnly && settings_.talk.enabled) collect_talk_frames();
}

// The explain graph's frames with the hand lifted and kept lifted for talk.min_s as it plays on.
void LegPlanner::collect_talk_frames() {
  auto state = db_->explain_state();
  if (!state) return;
  auto tips = db_->fingertip_board_m();
  const auto min_frames = static_cast<int>(std::lround(settings_.talk.min_s * db_->fps()));
  std::vector<std::uint32_t> frames;
  for (std::uint32_t f : state->graph_frames) {
    std::uint32_t g = f;
    int run = 0;
    while (tips[g].z >= settings_.talk.off_board_m && run < min_frames) {
      auto next = db_->next_frame(g);
      if (!next) break;
      g = *next;
      ++run;
    }
    // Every talk.stride-th frame of a lifted-hand run is enough to choose from (the scan is
    // per leg).
    if (run >= min_frames && (frames.empty() || f >= frames.back() + settings_.talk.stride || f < frames.back()))
      frames.push_back(f);
  }
  talk_ = ChestFacing(*db_, frames);
}

// The talk frame with the chest most turned to the visitor, near where the guide stands for
// the legs on either side (a far one would mean walking over and back).
std::uint32_t LegPlanner::pick_talk_frame(std::uint32_t from, std::uint32_t to) const {
  auto roots = db_->guide_root_world_m();
  auto floor_gap = [&](std::uint32_t a, std::uint32_t b) {
    return Eigen::Vector2f(roots[a].x - roots[b].x, roots[a].z - roots[b].z).norm();
  };
  float best = std::numeric_limits<float>::infinity();
  std::uint32_t best_frame = talk_.frame(0);
  for (std::size_t i = 0; i < talk_.size(); ++i) {
    const std::uint32_t f = talk_.frame(i);
    const float angle = talk_.angle_to(i, visitor_world_);
    const float cost = settings_.talk.per_rad * angle +
                       settings_.talk.per_rad_beyond * std::max(0.0f, angle - settings_.talk.turnable_rad) +
                       settings_.talk.per_m * (floor_gap(f, from) + floor_gap(f, to));
    if (cost < best) best = cost, best_frame = f;
  }
  return best_frame;
}

// Plays on from the talk frame while the hand stays lifted, for at most talk.max_s; returns the
// last frame played.
std::uint32_t LegPlanner::append_talk(std::uint32_t talk, std::size_t leg, std::vector<TimelineEntry>& timeline) const {
  auto tips = db_->fingertip_board_m();
  const auto max_frames = static_cast<int>(std::lround(settings_.talk.max_s * db_->fps()));
  std::uint32_t f = talk;
  for (int i = 1; i < max_frames; ++i) {
    auto next = db_->next_frame(f);
    if (!next || tips[*next].z < settings_.talk.off_board_m) break;
    f = *next;
    timeline.push_back({f, static_cast<std::int16_t>(leg), Phase::kApproach, 0.0f});
  }
  return f;
}

Status LegPlanner::begin(std::span<const BoardSegment> legs, const Eigen::Vector3f& visitor_world,
                         std::uint32_t from_frame, std::uint32_t neutral_frame) {
  if (legs.size() > settings_.max_legs)
    return make_error("planner: route has " + std::to_string(legs.size()) + " legs, at most " +
                      std::to_string(settings_.max_legs) + " are planned");
  if (variant_ != Variant::kIkOnly && query_.empty())
    return make_error(db_->name() + ": the explain state has no frames in its graph");
  if (from_frame >= db_->frame_count() || neutral_frame >= db_->frame_count())
    return make_error("planner: start frame out of range");
  legs_.assign(legs.begin(), legs.end());
  visitor_world_ = visitor_world;
  next_leg_ = 0;
  last_frame_ = from_frame;
  neutral_frame_ = neutral_frame;
  ik_hand_uv_ = legs.empty() ? Eigen::Vector2f::Zero() : legs.front().start_uv;
  return {};
}

bool LegPlanner::plan_next(std::vector<TimelineEntry>& timeline) {
  if (done()) return false;
  if (variant_ == Variant::kIkOnly) plan_ik_leg(next_leg_, timeline);
  else plan_graph_leg(next_leg_, timeline);
  ++next_leg_;
  return true;
}

void LegPlanner::plan_graph_leg(std::size_t leg, std::vector<TimelineEntry>& timeline) {
  const BoardSegment& segment = legs_[leg];
  std::uint32_t t_start = query_.find({segment.start_uv.x(), segment.start_uv.y(), 0.0f}, visitor_world_);
  std::uint32_t t_end = query_.find({segment.end_uv.x(), segment.end_uv.y(), 0.0f}, visitor_world_);
  const std::size_t approach_begin = timeline.size();
  std::uint32_t from = last_frame_;
  if (leg > 0 && !talk_.empty()) {
    const std::uint32_t talk = pick_talk_frame(last_frame_, t_start);
    append_path(from, talk, nullptr, Phase::kApproach, leg, false, timeline);
    from = append_talk(talk, leg, timeline);
  }
  append_path(from, t_start, nullptr, Phase::kApproach, leg, false, timeline);
  // One time-based progress over the whole approach (the correction's reach follows it).
  const std::size_t approach_count = timeline.size() - approach_begin;
  for (std::size_t i = 0; i < approach_count; ++i)
    timeline[approach_begin + i].progress =
        approach_count > 1 ? static_cast<float>(i) / static_cast<float>(approach_count - 1) : 1.0f;
  append_path(t_start, t_end, &segment, Phase::kTrace, leg, true, timeline);
  last_frame_ = t_end;
}

// The path's frames go onto the timeline with a time-based progress through the phase. When
// the search fails (a frame outside the graph), the destination is played directly: the
// player's inertialisation turns the jump into a blend.
void LegPlanner::append_path(std::uint32_t from, std::uint32_t to, const BoardSegment* segment, Phase phase,
                             std::size_t leg, bool include_first, std::vector<TimelineEntry>& timeline) {
  if (!search_.search(from, to, segment, settings_.max_path_frames, path_)) {
    path_.clear();
    if (include_first) path_.push_back(from);
    path_.push_back(to);
  }
  std::size_t first = include_first ? 0 : 1;
  std::size_t count = path_.size() > first ? path_.size() - first : 0;
  for (std::size_t i = 0; i < count; ++i) {
    float progress = count > 1 ? static_cast<float>(i) / static_cast<float>(count - 1) : 1.0f;
    timeline.push_back({path_[first + i], static_cast<std::int16_t>(leg), phase, progress});
  }
}

void LegPlanner::append_hold(std::uint32_t frame, Phase phase, std::size_t leg, int ticks,
                             std::vector<TimelineEntry>& timeline) const {
  for (int i = 0; i < ticks; ++i) {
    float progress = ticks > 1 ? static_cast<float>(i) / static_cast<float>(ticks - 1) : 1.0f;
    timeline.push_back({frame, static_cast<std::int16_t>(leg), phase, progress});
  }
}

// Fitts' law for the reach (MT = a + b·log2(2D/W), a = 0.15 s, b = 0.12 s/bit, W = 2 cm), then
// the trace at a steady speed.
void LegPlanner::plan_ik_leg(std::size_t leg, std::vector<TimelineEntry>& timeline) {
  const BoardSegment& segment = legs_[leg];
  float reach_m = (segment.start_uv - ik_hand_uv_).norm();
  float reach_s = leg == 0 ? 0.9f : 0.15f + 0.12f * std::log2(std::max(2.0f, 2.0f * reach_m / 0.02f));
  float trace_s = std::max(0.4f, segment.length_m() / settings_.ik_trace_speed_m_s);
  int fps = static_cast<int>(std::lround(db_->fps()));
  append_hold(neutral_frame_, Phase::kApproach, leg, std::max(1, static_cast<int>(std::lround(reach_s * fps))),
              timeline);
  append_hold(neutral_frame_, Phase::kTrace, leg, std::max(2, static_cast<int>(std::lround(trace_s * fps))), timeline);
  ik_hand_uv_ = segment.end_uv;
}

}  // namespace kiosk::planner
