// Dijkstra on a state's motion graph (paper, step 2): the cheapest way to play from one frame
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
// All buffers are sized once for the database; search() allocates nothing. A search with a
// segment first computes every frame's stray cost (one pass over the fingertips), so a jump's
// run costs O(1).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "motion/motion_database.hpp"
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
};

class GraphSearch {
 public:
  explicit GraphSearch(const motion::MotionDatabase& db, SearchCosts costs = {});

  // Writes the frames from `from` to `to` inclusive into `path` (cleared first; its capacity is
  // kept). False when `to` cannot be reached from `from`, or the path would not fit in
  // max_frames. `segment`, when given, adds the stray cost.
  bool search(std::uint32_t from, std::uint32_t to, const BoardSegment* segment, std::size_t max_frames,
              std::vector<std::uint32_t>& path);

 private:
  struct Item {
    float cost;
    std::uint32_t frame;
  };
  void relax(std::uint32_t from, std::uint32_t to, float edge_cost, std::uint32_t via);
  void relax_jump(std::uint32_t from, std::uint32_t transition, std::uint32_t goal);
  void prepare_jump_costs();
  void prepare_stray(const BoardSegment* segment);
  float run_cost(std::uint32_t first, std::uint32_t last) const;
  bool build_path(std::uint32_t from, std::uint32_t to, std::size_t max_frames, std::vector<std::uint32_t>& path) const;
  void push(Item item);
  Item pop();

  const motion::MotionDatabase* db_;
  SearchCosts costs_;
  float dt_s_;
  std::vector<float> cost_;
  std::vector<std::uint32_t> parent_;
  std::vector<std::uint32_t> via_;  // the jump's destination frame when reached by a jump run
  std::vector<std::uint32_t> stamp_;
  std::vector<Item> heap_;
  std::vector<std::uint32_t> run_end_;  // last frame of the run after a jump to each frame
  std::vector<float> jump_cost_;        // per transition: the fixed part of its cost
  std::vector<float> stray_;            // stray cost per frame for the current segment
  std::vector<double> stray_prefix_;    // running sum of stray_ (prefix[f] = sum below f)
  bool stray_active_ = true;
  std::uint32_t search_id_ = 0;
};

}  // namespace kiosk::planner
