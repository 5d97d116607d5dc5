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
// once for the database; search() allocates nothing. A frame's stray cost is worked out each
// time it is needed, from the fingertip beside the frame's links (cheaper than a cache line a
// frame to keep it in).
#pragma once

#include <algorithm>
#include <cmath>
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

  // The graph, copied once into what the search reads per frame and per jump, each in one
  // place: a search reaches frames all over the database, and on a kiosk the tick's work
  // between two legs has pushed them out of the caches, so what a frame costs the search is
  // mostly how many cache lines it touches (one array per field took 5-8 lines a frame). The
  // fingertips stay apart: a run of frames reads only theirs.
  struct FrameLinks {       // a quarter of a cache line
    std::uint32_t next;     // the frame played next, kNone at a clip's end
    std::uint32_t jumps;    // its jumps: jumps_[jumps .. next frame's jumps)
    std::uint32_t run_end;  // the last frame of the run after a jump landing here
    std::uint32_t ends;     // jumps whose run ends here: ends_[ends .. next frame's ends)
  };
  struct Jump {  // a transition, forward
    std::uint32_t to;
    float cost;  // its fixed cost
  };
  struct JumpIn {  // a transition, backward from the end of its run
    std::uint32_t from;
    std::uint32_t to;
    float cost;
  };

  // What the search keeps per frame, in half a cache line: the forward half's label and the
  // backward half's (graph_search_both_ways.cpp). `mark` says which are this search's.
  struct alignas(32) Node {
    float cost;   // cheapest cost found from `from`
    float bound;  // forward only: the landmarks' lower bound on the cost to the goal;
                  // both ways: their potential, for both halves
    std::uint32_t parent;
    std::uint32_t via;        // the jump's destination frame when reached by a jump run
    float back_cost;          // cheapest cost found to the goal
    std::uint32_t back_next;  // the frame this one leads to on the way there
    std::uint32_t back_via;   // the jump's destination frame, or kNone when played on
    std::uint32_t mark;       // epoch_ << 2 | kForward | kBackward, when `bound` is this search's
  };
  static constexpr std::uint32_t kForward = 1, kBackward = 2;
  bool touched(const Node& n) const { return n.mark >> 2 == epoch_; }
  bool labelled(const Node& n, std::uint32_t side) const { return touched(n) && (n.mark & side) != 0; }
  // A frame the search reaches for the first time gets its bound, and no label yet.
  void touch(Node& n, std::uint32_t frame);
  bool improves(Node& node, std::uint32_t frame, std::uint32_t side, float c);
  void label_start(std::uint32_t from);
  void next_epoch();
  // A jump run's cost from its landing frame to its end, kept for the search.
  struct RunCost {
    float cost;
    std::uint32_t epoch;
  };

  bool search_both_ways(std::uint32_t from, std::uint32_t to, std::size_t max_frames, std::vector<std::uint32_t>& path);
  bool search_forward(std::uint32_t from, std::uint32_t to, std::size_t max_frames, std::vector<std::uint32_t>& path);
  void expand_forward(std::uint32_t frame, std::uint32_t goal);
  void expand_backward(std::uint32_t frame, std::uint32_t goal);
  void relax_back(std::uint32_t frame, std::uint32_t pred, float edge_cost, std::uint32_t via);
  void meet(std::uint32_t frame, float cost);
  bool append_back_path(std::uint32_t from, std::uint32_t to, std::size_t max_frames,
                        std::vector<std::uint32_t>& path) const;
  void build_links();
  void build_reverse_index();
  void aim_landmarks(std::uint32_t from, std::uint32_t to);

  void relax(std::uint32_t from, std::uint32_t to, float edge_cost, std::uint32_t via);
  void relax_play(std::uint32_t from, std::uint32_t goal);
  void relax_jump(std::uint32_t from, const Jump& jump, std::uint32_t goal);
  void set_segment(const BoardSegment* segment);
  // How far the frame's fingertip strays from the current segment, as cost: BoardSegment::distance
  // with the segment's constants worked out once per search (set_segment). Inline: it is most
  // of a trace's arithmetic.
  float stray(std::uint32_t frame) const {
    if (segment_ == nullptr) return 0.0f;
    const motion::Float3& p = tips_[frame];
    const StrayLine& s = stray_line_;
    float pu = p.x - s.u, pv = p.y - s.v;
    float t = std::clamp((pu * s.du + pv * s.dv) * s.inv_len2, 0.0f, 1.0f);
    float eu = pu - t * s.du, ev = pv - t * s.dv;
    return s.weight * std::sqrt(eu * eu + ev * ev + p.z * p.z);
  }
  float run_cost(std::uint32_t first, std::uint32_t last);
  // A bound on the heap entries one search pops. With the non-negative costs a validated blob
  // gives (motion_validate.cpp), a frame is settled once per side and every entry comes from a
  // relaxation, so a search pops far fewer; a cost that broke that (a negative or NaN cost) could
  // otherwise relabel frames forever. Out of budget, the search says "no path".
  std::size_t pop_budget() const { return 8 * (nodes_.size() + jumps_.size()) + 64; }
  bool build_path(std::uint32_t from, std::uint32_t to, std::size_t max_frames, std::vector<std::uint32_t>& path) const;

  const motion::MotionDatabase* db_;
  SearchCosts costs_;
  float dt_s_;
  std::vector<float> jump_cost_;            // per transition: the fixed part of its cost
  std::vector<FrameLinks> frames_;          // per frame, and one past the last
  std::vector<std::uint8_t> choice_;        // 1: the frame has jumps out, or a jump's run ends on it
  std::span<const motion::Float3> tips_;    // the fingertips (board frame): a run's are 1-2 lines
  std::vector<Jump> jumps_;                 // by the frame they leave
  std::vector<JumpIn> ends_;                // by the frame their run ends on
  std::vector<std::uint32_t> lands_begin_;  // transitions landing on frame f (for the goal):
  std::vector<JumpIn> lands_;               //   lands_[lands_begin_[f] .. lands_begin_[f + 1])
  std::vector<Node> nodes_;
  std::vector<RunCost> runs_;  // per landing frame: its whole run
  FrameHeap heap_;
  FrameHeap back_heap_;
  std::uint32_t from_ = 0;  // this search's start
  float best_cost_ = 0.0f;  // both ways: the cheapest path through a frame both reached
  std::uint32_t meet_ = 0;  // ... and that frame
  const BoardSegment* segment_ = nullptr;
  struct StrayLine {  // the current segment: start, start to end, 1 / length², weight · dt
    float u, v, du, dv, inv_len2, weight;
  } stray_line_{};
  std::uint32_t epoch_ = 0;  // this search's number (30 bits, wraps)
  float last_cost_ = 0.0f;
  LandmarkBounds landmarks_;
};

}  // namespace kiosk::planner
