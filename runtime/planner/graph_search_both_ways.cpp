// The search from both ends: A* forward from `from` and backward from the goal, each settling
// the frames nearer its own end, until no path through a frame both have reached can be
// cheaper than the best found. Each settles about half the cost radius: far fewer frames than
// one search over the whole radius (measured on the default content's legs: p99 0.5 → 0.28 ms
// for approaches, 1.1 → 0.7 ms for traces, where the stray cost makes the time bound weak). Both
// use the landmarks' average potential p (forward keys cost + p, backward keys cost − p), so the
// stop test is top_forward + top_backward ≥ best. Same graph, same costs, same optimum as
// search_forward. Which half goes next: the one with fewer frames waiting (Pohl's cardinality
// rule). The goal of a leg often has many ways in (jumps landing near it) and few out of the
// start, so balancing by how far each half's keys had got let the backward half settle most
// frames; by the waiting frames the cheaper half goes further (replayed legs, cold caches:
// p99 0.25 → 0.14 ms for approaches, 0.61 → 0.33 ms for traces; same paths).
#include <algorithm>
#include <limits>

#include "planner/graph_search.hpp"

namespace kiosk::planner {

// Reverse adjacency, once: the transitions by the frame their run ends on (FrameLinks::ends) and
// by the frame they land on.
void GraphSearch::build_reverse_index() {
  std::uint32_t n = static_cast<std::uint32_t>(frames_.size() - 1), edges = static_cast<std::uint32_t>(jumps_.size());
  std::vector<JumpIn> in(edges);
  for (std::uint32_t f = 0; f < n; ++f)
    for (std::uint32_t e = frames_[f].jumps; e < frames_[f + 1].jumps; ++e)
      in[e] = JumpIn{f, jumps_[e].to, jumps_[e].cost};
  auto group = [&](auto key, std::vector<std::uint32_t>& begin, std::vector<JumpIn>& list) {
    begin.assign(n + 1, 0);
    for (std::uint32_t e = 0; e < edges; ++e) ++begin[key(e) + 1];
    for (std::uint32_t f = 0; f < n; ++f) begin[f + 1] += begin[f];
    list.resize(edges);
    std::vector<std::uint32_t> fill(begin.begin(), begin.end() - 1);
    for (std::uint32_t e = 0; e < edges; ++e) list[fill[key(e)]++] = in[e];
  };
  std::vector<std::uint32_t> ends_begin;
  group([&](std::uint32_t e) { return frames_[jumps_[e].to].run_end; }, ends_begin, ends_);
  for (std::uint32_t f = 0; f <= n; ++f) frames_[f].ends = ends_begin[f];
  group([&](std::uint32_t e) { return jumps_[e].to; }, lands_begin_, lands_);
}

void GraphSearch::meet(std::uint32_t frame, float cost) {
  if (cost >= best_cost_) return;
  best_cost_ = cost;
  meet_ = frame;
}

void GraphSearch::relax_back(std::uint32_t frame, std::uint32_t pred, float edge_cost, std::uint32_t via) {
  float c = nodes_[frame].back_cost + edge_cost;
  Node& node = nodes_[pred];
  if (!improves(node, pred, kBackward, c)) return;
  node.back_cost = c;
  node.back_next = frame;
  node.back_via = via;
  if (labelled(node, kForward)) meet(pred, node.cost + c);
  if (!back_heap_.full()) back_heap_.push({c - node.bound, pred});
}

// The edges into `frame`, backwards: playing on from the nearest frame where the forward search
// has a choice (or its start), and jumps whose run ends here — or, at the goal, passes it.
void GraphSearch::expand_backward(std::uint32_t frame, std::uint32_t goal) {
  if (frame > 0 && frames_[frame - 1].next == frame) {
    float c = dt_s_ + stray(frame);
    std::uint32_t p = frame - 1;
    while (!choice_[p] && p != from_ && p > 0 && frames_[p - 1].next == p) c += dt_s_ + stray(p--);
    if (choice_[p] || p == from_) relax_back(frame, p, c, kNone);
  }
  if (frame != goal) {
    std::uint32_t begin = frames_[frame].ends, end = frames_[frame + 1].ends;
    for (std::uint32_t i = begin; i < end; ++i) {  // as in expand_forward
      __builtin_prefetch(&nodes_[ends_[i].from]);
      __builtin_prefetch(&runs_[ends_[i].to]);
      landmarks_.prefetch(ends_[i].from);
    }
    for (std::uint32_t i = begin; i < end; ++i)
      relax_back(frame, ends_[i].from, ends_[i].cost + run_cost(ends_[i].to, frame), ends_[i].to);
    return;
  }
  // The forward search stops a jump's run at the goal: every landing at most a run before it.
  std::uint32_t earliest =
      goal >= static_cast<std::uint32_t>(costs_.min_frames_after_jump) ? goal - costs_.min_frames_after_jump + 1 : 0;
  for (std::uint32_t first = goal + 1; first-- > earliest;) {
    if (frames_[first].run_end < goal) break;  // the run from `first` does not reach the goal
    for (std::uint32_t i = lands_begin_[first]; i < lands_begin_[first + 1]; ++i)
      relax_back(frame, lands_[i].from, lands_[i].cost + run_cost(first, goal), first);
  }
}

bool GraphSearch::search_both_ways(std::uint32_t from, std::uint32_t to, std::size_t max_frames,
                                   std::vector<std::uint32_t>& path) {
  aim_landmarks(from, to);
  heap_.clear();
  back_heap_.clear();
  label_start(from);
  const Node& start = nodes_[from];
  Node& goal = nodes_[to];
  if (!touched(goal)) touch(goal, to);
  goal.back_cost = 0.0f;
  goal.back_next = to;
  goal.back_via = kNone;
  goal.mark |= kBackward;
  best_cost_ = from == to ? 0.0f : std::numeric_limits<float>::infinity();
  meet_ = to;
  heap_.push({start.bound, from});
  back_heap_.push({-goal.bound, to});
  std::size_t pops_left = pop_budget();
  while (!heap_.empty() && !back_heap_.empty() && heap_.top_key() + back_heap_.top_key() < best_cost_ &&
         pops_left-- > 0) {
    if (heap_.size() <= back_heap_.size()) {
      auto [key, frame] = heap_.pop();
      if (key > nodes_[frame].cost + nodes_[frame].bound) continue;  // a stale entry
      if (frame != to) expand_forward(frame, to);
    } else {
      auto [key, frame] = back_heap_.pop();
      if (key > nodes_[frame].back_cost - nodes_[frame].bound) continue;
      if (frame != from) expand_backward(frame, to);
    }
  }
  if (best_cost_ == std::numeric_limits<float>::infinity()) return false;
  last_cost_ = best_cost_;
  return build_path(from, meet_, max_frames, path) && append_back_path(meet_, to, max_frames, path);
}

// After the forward half (from .. meet), the frames on to the goal by the backward labels.
bool GraphSearch::append_back_path(std::uint32_t meet, std::uint32_t to, std::size_t max_frames,
                                   std::vector<std::uint32_t>& path) const {
  for (std::uint32_t n = meet; n != to;) {
    const Node& node = nodes_[n];
    for (std::uint32_t f = node.back_via == kNone ? n + 1 : node.back_via; f <= node.back_next; ++f) {
      if (path.size() == max_frames) return false;
      path.push_back(f);
    }
    n = node.back_next;
  }
  return true;
}

}  // namespace kiosk::planner
