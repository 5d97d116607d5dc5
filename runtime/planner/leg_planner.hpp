// Planning a route explanation, one leg at a time (paper, steps 1–2 for every segment w_i):
// eq. (1) picks t_start and t_end for the leg's start and end points and where the visitor
// stands, then Dijkstra finds the way there from what is already planned (approach) and from
// t_start to t_end with the fingertip kept near the leg (trace). Each call of plan_next() plans
// one leg and appends its frames to the timeline, so the player can call it once per tick
// ahead of playback and no tick waits for more than one leg's search.
//
// For the ik-only variant there is no graph: the timeline holds the neutral standing frame,
// with a reach to each leg's start and a trace along it timed like a person (Fitts' law for the
// reach, 0.15 m/s along the line).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "core/result.hpp"
#include "motion/motion_database.hpp"
#include "planner/chest_facing.hpp"
#include "planner/graph_search.hpp"
#include "planner/pose_query.hpp"
#include "planner/segment.hpp"
#include "planner/timeline.hpp"
#include "planner/variant.hpp"

namespace kiosk::planner {

// Between legs the guide lifts the hand and turns to the visitor while it says the next leg:
// the approach to leg 1 and later goes through a captured "talk" frame (the explain state's
// frames with the hand lifted off the board, as the performer lifts it to talk) chosen by where
// the visitor stands, and plays on from it, before the reach to the next leg's start.
struct TalkSettings {
  bool enabled = true;
  float off_board_m = 0.15f;  // the fingertip at least this far from the board: the hand is lifted
  float min_s = 0.6f;         // a talk frame has at least this much lifted-hand motion after it
  float max_s = 2.5f;         // of which this much is played
  std::uint32_t stride = 6;   // talk frames chosen from: one every this many frames
  float per_rad = 1.0f;       // cost of the chest's horizontal angle away from the visitor's head
  // ... and per radian beyond what the trunk's turn (GazeSettings::trunk_max_rad) and 35° more
  // make up: the chest is then not within 45° of the visitor
  float per_rad_beyond = 5.0f;
  float turnable_rad = 1.2f;
  float per_m = 1.0f;  // cost per metre of the root from where the legs on either side stand
};

struct LegPlanSettings {
  PoseQueryWeights query;
  TalkSettings talk;
  SearchCosts search;
  std::size_t max_path_frames = 30 * 30;  // one search never plans more than 30 s
  std::size_t max_legs = 64;
  float ik_trace_speed_m_s = 0.15f;  // human-motion.md: tracing at 0.1–0.3 m/s
};

class LegPlanner {
 public:
  LegPlanner(const motion::MotionDatabase& db, Variant variant, LegPlanSettings settings = {});

  // Starts a route. `from_frame` is the frame playing now (its successors are planned from it);
  // `neutral_frame` is the standing pose the ik-only variant holds.
  Status begin(std::span<const BoardSegment> legs, const Eigen::Vector3f& visitor_world, std::uint32_t from_frame,
               std::uint32_t neutral_frame);
  // Plans the next leg onto the end of `timeline`; false when every leg is planned.
  bool plan_next(std::vector<TimelineEntry>& timeline);
  bool done() const { return next_leg_ >= legs_.size(); }
  std::size_t planned_legs() const { return next_leg_; }
  std::span<const BoardSegment> legs() const { return legs_; }

 private:
  void plan_graph_leg(std::size_t leg, std::vector<TimelineEntry>& timeline);
  void plan_ik_leg(std::size_t leg, std::vector<TimelineEntry>& timeline);
  void append_path(std::uint32_t from, std::uint32_t to, const BoardSegment* segment, Phase phase, std::size_t leg,
                   bool include_first, std::vector<TimelineEntry>& timeline);
  std::uint32_t pick_talk_frame(std::uint32_t from, std::uint32_t to) const;
  std::uint32_t append_talk(std::uint32_t talk, std::size_t leg, std::vector<TimelineEntry>& timeline) const;
  void collect_talk_frames();
  void append_hold(std::uint32_t frame, Phase phase, std::size_t leg, int ticks,
                   std::vector<TimelineEntry>& timeline) const;

  const motion::MotionDatabase* db_;
  Variant variant_;
  LegPlanSettings settings_;
  PoseQuery query_;
  GraphSearch search_;
  ChestFacing talk_;  // the talk frames and where their chests face
  std::vector<BoardSegment> legs_;
  std::vector<std::uint32_t> path_;
  Eigen::Vector3f visitor_world_ = Eigen::Vector3f::Zero();
  Eigen::Vector2f ik_hand_uv_ = Eigen::Vector2f::Zero();  // where the ik-only hand was last
  std::size_t next_leg_ = 0;
  std::uint32_t last_frame_ = 0;
  std::uint32_t neutral_frame_ = 0;
};

}  // namespace kiosk::planner
