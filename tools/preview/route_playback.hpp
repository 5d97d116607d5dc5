// The route explanation played through, before anything is drawn: one GuidePlayer per variant,
// all fed the same legs and visitor, ticked in lockstep: ~1 s of idle, start_route, then
// plan_ahead() + tick() until every player has finished explaining (90 s at most; a player
// that finishes early keeps ticking in idle), then ~1 s of idle. Each tick's pose and what it
// was for are copied out, with how far the fingertip has traced the leg, so that the renderer
// can then draw any tick and the tool knows the frame count up front.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <span>
#include <vector>

#include "core/result.hpp"
#include "map/legs.hpp"
#include "planner/guide_player.hpp"
#include "planner/route_explanation.hpp"
#include "planner/variant.hpp"
#include "route_content.hpp"

namespace kiosk::preview {

struct PlayedTick {
  std::vector<Eigen::Vector3f> positions_m;  // world frame, one per joint
  std::vector<Eigen::Quaternionf> rotations;
  planner::Phase phase = planner::Phase::kIdle;
  bool explaining = false;
  int leg = -1;                  // the leg being approached or traced
  planner::TraceProgress trace;  // how far the finger has traced the route
  Eigen::Vector3f fingertip_m = Eigen::Vector3f::Zero();
  Eigen::Vector3f target_m = Eigen::Vector3f::Zero();
};

struct PlayedVariant {
  planner::Variant variant = planner::Variant::kFull;
  std::vector<PlayedTick> ticks;
  int explain_ticks = 0;            // ticks spent explaining
  std::size_t jumps = 0;            // transitions taken
  int trace_ticks = 0;              // ticks spent tracing
  double trace_distance_sum_m = 0;  // fingertip to the traced leg, summed over them
  double mean_trace_distance_m() const { return trace_ticks ? trace_distance_sum_m / trace_ticks : 0; }
};

struct Playback {
  std::vector<PlayedVariant> variants;            // all with the same number of ticks
  std::vector<Eigen::Vector3f> bind_positions_m;  // the neutral standing pose, root at x = z = 0
  std::vector<Eigen::Quaternionf> bind_rotations;
  float fps = 30;
  std::size_t tick_count() const { return variants.empty() ? 0 : variants[0].ticks.size(); }
};

struct PlaybackOptions {
  int idle_before_ticks = 30;
  int idle_after_ticks = 30;
  float max_explain_s = 90;
};

Result<Playback> play_route(const RouteContent& content, std::span<const planner::Variant> variants,
                            const Eigen::Vector3f& visitor_world, const PlaybackOptions& options = {});

}  // namespace kiosk::preview
