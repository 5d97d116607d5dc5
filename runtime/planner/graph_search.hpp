// The paper's Dijkstra on a state's motion graph (step 2): the cheapest way to play from one frame
// to another. The nodes are frames; the edges are "play the next frame" and the graph's
// transitions. Edge cost, in seconds-equivalent:
//   dt                                        every frame played
//   + jump_cost_s + jump_cost_per_m · d       a transition (d: its RMS joint distance)
//   + jump_cost_per_rad_s · max(0, s − jump_free_speed_rad_s)
//                                             s: the blend's estimated added joint speed, the
//                                             largest over joints of |Δω| + offset_speed · |Δq|
//                                             (rotation and angular-velocity mismatch between
//                                             the frame left and the one landed on; the joint
//                                             distance d, of positions, misses twists and the
//                                             head, and velocity)
// A transition is taken together with the min_frames_after_jump frames that follow its
// destination, so two jumps are never closer than that: a blend must settle before the next
// one starts (back-to-back jumps make the blended pose drift).
//   + stray_weight · |fingertip − segment| · dt   when a segment is set: how far the fingertip
//                                             strays from the leg on the way
// The search is A* from both ends at once: LandmarkBounds gives lower bounds on the cost left
// to the goal and from the start, so only frames that could lie on a cheaper path are settled
// (the path is the one Dijkstra finds). Traces search without them: their bounds are of time,
// and a trace's cost is mostly stray.
// Frames where the search has no choice (no jumps out, no jump's run ending there) get no
// label: playing on walks past them to the next frame with a choice. All buffers are sized
// once for the database; search() allocates nothing. A frame's stray cost is computed when
// the search first reaches it.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "motion/motion_database.hpp"
#include "planner/frame_heap.hpp"
#include "planner/landmark_bounds.hpp"
#include "planner/segment.hpp"

namespace kiosk::planner {

struct SearchCosts {
  float jump_cost_s = 0.1f;
  float jump_cost_per_m = 2.0f;
  float stray_weight_per_m = 40.0f;
  int min_frames_after_jump = 8;
  float jump_cost_per_rad_s = 0.3f;
  float jump_free_speed_rad_s = 3.0f;
  float offset_speed_per_rad = 6.4f;  // peak speed of a decaying offset per radian (0.08 s halflife)
  bool use_landmarks = true;          // false: plain Dijkstra (same paths, more frames settled)
  bool both_ways = true;              // A* from both ends (same paths; false: from the start only)
};

class GraphSearch {
 public:
  explicit GraphSearch(const motion::MotionDatabase& db, SearchCosts costs = {});

  // Writes the frames from `from` to `to` inclusive into `path` (cleared first; its capacity is
  // kept). False when `to` cannot be reached from `from`, or the path would not fit in
  // max_frames. `segment`, when given, adds the stray cost.
  bool search(std::uint32_t from, std::uint32_t to, const BoardSegment* segment, std::size_t max_frames,
              std::vector<std::uint32_t>& path);
  // The cost of the path the last successful search() found.
  float last_cost() const { return last_cost_; }

 private:
  static constexpr std::uint32_t kNone = 0xffffffffu;  // no next frame; reached by playing on

  // Both ways (graph_search_both_ways.cpp): A* from each end with the landmarks' potential.
  struct BackNode {
    float cost;          // cheapest cost found to the goal
    float potential;     // the landmarks' potential (LandmarkBounds::potential)
    std::uint32_t next;  // the frame this one leads to on the way
    std::uint32_t via;   // the jump's destination frame, or kNone when played on
    std::uint32_t stamp;
  };
  // A jump run's cost from its landing frame to its end, kept for the search.
  struct RunCost {
    float cost;
    std::uint32_t stamp;
  };

  // What the search keeps per frame, all in one cache line: the forward half's label, the
  // backward half's, and the run from this frame.
  struct alignas(64) Node {
    float cost;                 // cheapest cost found from `from`
    float bound;                // the landmarks' lower bound on the cost left to the goal
    float stray;                // stray cost of playing this frame for the current segment
    std::uint32_t parent;
    std::uint32_t via;          // the jump's destination frame when reached by a jump run
    std::uint32_t stamp;        // search_id_ when cost/bound/parent/via are this search's
    std::uint32_t stray_stamp;  // search_id_ when stray is
    BackNode back;
    RunCost run;                // when this frame is a jump's landing: its whole run
  };

  bool search_both_ways(std::uint32_t from, std::uint32_t to, std::size_t max_frames, std::vector<std::uint32_t>& path);
  bool search_forward(std::uint32_t from, std::uint32_t to, std::size_t max_frames, std::vector<std::uint32_t>& path);
  void expand_forward(std::uint32_t frame, std::uint32_t goal);
  void expand_backward(std::uint32_t frame, std::uint32_t goal);
  void relax_back(std::uint32_t frame, std::uint32_t pred, float edge_cost, std::uint32_t via);
  void meet(std::uint32_t frame, float cost);
  bool append_back_path(std::uint32_t from, std::uint32_t to, std::size_t max_frames, std::vector<std::uint32_t>& path) const;
  void build_reverse_index();
  void aim_landmarks(std::uint32_t from, std::uint32_t to);

  void relax(std::uint32_t from, std::uint32_t to, float edge_cost, std::uint32_t via);
  void relax_play(std::uint32_t from, std::uint32_t goal);
  void relax_jump(std::uint32_t from, std::uint32_t transition, std::uint32_t goal);
  float stray(std::uint32_t frame);
  float run_cost(std::uint32_t first, std::uint32_t last);
  bool build_path(std::uint32_t from, std::uint32_t to, std::size_t max_frames, std::vector<std::uint32_t>& path) const;

  // The graph, copied into flat arrays once: frame f plays next_[f] (kNone at a clip's end) or
  // jumps along transitions [edge_begin_[f], edge_begin_[f + 1]).
  const motion::MotionDatabase* db_;
  SearchCosts costs_;
  float dt_s_;
  std::vector<std::uint32_t> next_;
  std::vector<std::uint32_t> edge_begin_;
  std::vector<std::uint32_t> edge_to_;
  std::vector<std::uint32_t> run_end_;  // last frame of the run after a jump to each frame
  std::vector<float> jump_cost_;        // per transition: the fixed part of its cost
  std::vector<std::uint8_t> choice_;    // 1: the frame has jumps out, or a jump's run ends on it
  std::vector<std::uint32_t> edge_from_;     // per transition: the frame it leaves
  std::vector<std::uint32_t> ends_begin_;    // transitions whose run ends on frame f:
  std::vector<std::uint32_t> ends_edges_;    //   ends_edges_[ends_begin_[f] .. ends_begin_[f + 1])
  std::vector<std::uint32_t> lands_begin_;   // transitions landing on frame f, likewise
  std::vector<std::uint32_t> lands_edges_;
  std::vector<Node> nodes_;
  FrameHeap heap_;
  FrameHeap back_heap_;
  bool both_ways_ = false;      // this search runs from both ends (Node::bound holds the potential)
  std::uint32_t from_ = 0;      // this search's start
  float best_cost_ = 0.0f;      // both ways: the cheapest path through a frame both reached
  std::uint32_t meet_ = 0;      // ... and that frame
  const BoardSegment* segment_ = nullptr;
  std::uint32_t search_id_ = 0;
  float last_cost_ = 0.0f;
  LandmarkBounds landmarks_;
};

}  // namespace kiosk::planner
