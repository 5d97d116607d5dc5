#include "planner/graph_search.hpp"

#include <algorithm>
#include <limits>

#include "planner/inertializer.hpp"

namespace kiosk::planner {
namespace {

// The local rotations and angular velocities (zero where no frame leads into it) of every frame
// a transition leaves or lands on, decoded in one pass over the frames: each frame once, and its
// predecessor's rotations are the ones just decoded.
struct FrameMotions {
  std::size_t joints = 0;
  std::vector<std::uint32_t> slot;  // per frame: index into the arrays below, or kNoSlot
  std::vector<Eigen::Quaternionf> rotations;
  std::vector<Eigen::Vector3f> velocities;
  static constexpr std::uint32_t kNoSlot = 0xffffffffu;

  const Eigen::Quaternionf* rotation(std::uint32_t f) const { return &rotations[slot[f] * joints]; }
  const Eigen::Vector3f* velocity(std::uint32_t f) const { return &velocities[slot[f] * joints]; }
};

FrameMotions transition_frame_motions(const motion::MotionDatabase& db) {
  FrameMotions m;
  m.joints = static_cast<std::size_t>(db.joint_count());
  m.slot.assign(db.frame_count(), FrameMotions::kNoSlot);
  std::uint32_t used = 0;
  for (std::uint32_t f = 0; f < db.frame_count(); ++f)
    for (const auto& t : db.transitions(f)) {
      if (m.slot[f] == FrameMotions::kNoSlot) m.slot[f] = used++;
      if (m.slot[t.to_frame] == FrameMotions::kNoSlot) m.slot[t.to_frame] = used++;
    }
  m.rotations.resize(used * m.joints);
  m.velocities.resize(used * m.joints);
  // A frame is decoded when it or the next one is needed, so a needed frame's predecessor is
  // always the one decoded just before it.
  std::vector<Eigen::Quaternionf> now(m.joints), before(m.joints);
  for (std::uint32_t f = 0; f < db.frame_count(); ++f) {
    bool needed = m.slot[f] != FrameMotions::kNoSlot;
    bool next_needed = f + 1 < db.frame_count() && m.slot[f + 1] != FrameMotions::kNoSlot;
    if (!needed && !next_needed) continue;
    db.decode_rotations(f, now);
    if (needed) {
      bool led_into = f > 0 && db.next_frame(f - 1) == f;
      Eigen::Quaternionf* rot = &m.rotations[m.slot[f] * m.joints];
      Eigen::Vector3f* vel = &m.velocities[m.slot[f] * m.joints];
      for (std::size_t j = 0; j < m.joints; ++j) {
        rot[j] = now[j];
        vel[j] = led_into ? Eigen::Vector3f(quat_to_rotation_vector(now[j] * before[j].conjugate()) * db.fps())
                          : Eigen::Vector3f::Zero();
      }
    }
    std::swap(now, before);
  }
  return m;
}

// The fixed part of every transition's cost: duration-equivalent, joint distance, and how fast
// the blend would move the joints (the rotation and velocity mismatch at the jump).
std::vector<float> transition_costs(const motion::MotionDatabase& db, const SearchCosts& costs) {
  std::vector<float> jump_cost(db.all_transitions().size(), 0.0f);
  FrameMotions motions = transition_frame_motions(db);
  const auto& end_site = db.skeleton().is_end_site;
  for (std::uint32_t f = 0; f < db.frame_count(); ++f) {
    auto out = db.transitions(f);
    for (std::size_t k = 0; k < out.size(); ++k) {
      const Eigen::Quaternionf *qa = motions.rotation(f), *qb = motions.rotation(out[k].to_frame);
      const Eigen::Vector3f *wa = motions.velocity(f), *wb = motions.velocity(out[k].to_frame);
      float speed = 0;
      for (std::size_t j = 0; j < motions.joints; ++j)
        if (!end_site[j])
          speed =
              std::max(speed, (wa[j] - wb[j]).norm() + costs.offset_speed_per_rad *
                                                           quat_to_rotation_vector(qa[j] * qb[j].conjugate()).norm());
      jump_cost[db.first_transition(f) + k] =
          costs.jump_cost_s + costs.jump_cost_per_m * out[k].distance_m +
          costs.jump_cost_per_rad_s * std::max(0.0f, speed - costs.jump_free_speed_rad_s);
    }
  }
  return jump_cost;
}

// Where the run of natural frames after a jump ends, for every possible jump destination.
std::vector<std::uint32_t> run_ends(const motion::MotionDatabase& db, int min_frames_after_jump) {
  std::vector<std::uint32_t> run_end(db.frame_count());
  for (std::uint32_t f = 0; f < db.frame_count(); ++f) {
    std::uint32_t e = f;
    for (int i = 1; i < min_frames_after_jump; ++i) {
      auto next = db.next_frame(e);
      if (!next) break;
      e = *next;
    }
    run_end[f] = e;
  }
  return run_end;
}

}  // namespace

GraphSearch::GraphSearch(const motion::MotionDatabase& db, SearchCosts costs)
    : db_(&db),
      costs_(costs),
      dt_s_(1.0f / db.fps()),
      jump_cost_(transition_costs(db, costs)),
      landmarks_(db, jump_cost_, dt_s_, costs.use_landmarks ? LandmarkBounds::kLandmarks : 0) {
  std::uint32_t n = db.frame_count();
  build_links();
  build_reverse_index();
  nodes_.assign(n, Node{0.0f, 0.0f, 0, kNone, 0.0f, 0, kNone, 0});
  runs_.assign(n, RunCost{0.0f, 0});
  heap_.reserve(n + db.all_transitions().size() + 1);
  back_heap_.reserve(n + db.all_transitions().size() + 1);
}

void GraphSearch::build_links() {
  const motion::MotionDatabase& db = *db_;
  std::uint32_t n = db.frame_count();
  std::vector<std::uint32_t> run_end = run_ends(db, costs_.min_frames_after_jump);
  tips_ = db.fingertip_board_m();
  frames_.assign(n + 1, FrameLinks{kNone, 0, 0, 0});
  choice_.assign(n, 0);
  for (std::uint32_t f = 0; f < n; ++f) {
    frames_[f] = FrameLinks{db.next_frame(f).value_or(kNone), db.first_transition(f), run_end[f], 0};
    choice_[f] = db.transitions(f).empty() ? 0 : 1;
  }
  frames_[n].jumps = static_cast<std::uint32_t>(db.all_transitions().size());
  for (std::size_t e = 0; e < db.all_transitions().size(); ++e) {
    std::uint32_t to = db.all_transitions()[e].to_frame;
    jumps_.push_back(Jump{to, jump_cost_[e]});
    choice_[run_end[to]] = 1;
  }
}

void GraphSearch::set_segment(const BoardSegment* segment) {
  segment_ = segment;
  if (segment == nullptr) return;
  Eigen::Vector2f d = segment->end_uv - segment->start_uv;
  float len2 = d.squaredNorm();
  stray_line_ = StrayLine{segment->start_uv.x(),
                          segment->start_uv.y(),
                          d.x(),
                          d.y(),
                          len2 < 1e-12f ? 0.0f : 1.0f / len2,
                          costs_.stray_weight_per_m * dt_s_};
}

// Runs are consecutive frames (at most min_frames_after_jump of them). A whole run's cost
// (first to its run_end) is kept for the search: many jumps land on the same frame.
float GraphSearch::run_cost(std::uint32_t first, std::uint32_t last) {
  bool whole = last == frames_[first].run_end;
  if (whole && runs_[first].epoch == epoch_) return runs_[first].cost;
  float c = static_cast<float>(last - first + 1) * dt_s_;
  for (std::uint32_t f = first; f <= last; ++f) c += stray(f);
  if (whole) runs_[first] = RunCost{c, epoch_};
  return c;
}

void GraphSearch::touch(Node& node, std::uint32_t frame) {
  node.mark = epoch_ << 2;
  node.bound = costs_.both_ways ? landmarks_.potential(frame) : landmarks_.bound(frame);
}

// Epochs are 30 bits (the mark's other two say which halves labelled the frame); when they wrap,
// every mark and kept run is cleared so that none can look like this search's.
void GraphSearch::next_epoch() {
  epoch_ = (epoch_ + 1) & 0x3fffffffu;
  if (epoch_ != 0) return;
  for (Node& node : nodes_) node.mark = 0;
  for (RunCost& run : runs_) run.epoch = 0;
  epoch_ = 1;
}

// Whether cost c is cheaper than the frame's label on `side` (labelled or not, it is that
// side's now; a frame first reached gets its bound).
bool GraphSearch::improves(Node& node, std::uint32_t frame, std::uint32_t side, float c) {
  if (labelled(node, side)) return !((side == kForward ? node.cost : node.back_cost) <= c);
  if (!touched(node)) touch(node, frame);
  node.mark |= side;
  return true;
}

// The search's start: cost 0 from itself.
void GraphSearch::label_start(std::uint32_t from) {
  Node& start = nodes_[from];
  touch(start, from);
  start.cost = 0.0f;
  start.parent = from;
  start.via = kNone;
  start.mark |= kForward;
}

void GraphSearch::relax(std::uint32_t from, std::uint32_t to, float edge_cost, std::uint32_t via) {
  float c = nodes_[from].cost + edge_cost;
  Node& node = nodes_[to];
  if (!improves(node, to, kForward, c)) return;
  node.cost = c;
  node.parent = from;
  node.via = via;
  if (costs_.both_ways && labelled(node, kBackward)) meet(to, c + node.back_cost);
  if (!heap_.full()) heap_.push({c + node.bound, to});
}

// Playing on from a frame, as one edge to the next frame where the search has a choice (a frame
// with jumps out, or one a jump's run ends on) or to the goal: the frames between are played in
// any path through them, so they need no label of their own.
void GraphSearch::relax_play(std::uint32_t from, std::uint32_t goal) {
  float c = 0.0f;
  std::uint32_t f = from;
  do {
    f = frames_[f].next;
    c += dt_s_ + stray(f);
  } while (!choice_[f] && f != goal && frames_[f].next != kNone);
  relax(from, f, c, kNone);
}

// A jump to its destination and the natural frames after it, as one edge to the run's last
// frame (or to the goal, when the run passes it).
void GraphSearch::relax_jump(std::uint32_t from, const Jump& jump, std::uint32_t goal) {
  std::uint32_t first = jump.to, run_end = frames_[first].run_end;
  std::uint32_t last = (goal >= first && goal <= run_end) ? goal : run_end;
  relax(from, last, jump.cost + run_cost(first, last), first);
}

bool GraphSearch::build_path(std::uint32_t from, std::uint32_t to, std::size_t max_frames,
                             std::vector<std::uint32_t>& path) const {
  for (std::uint32_t n = to;;) {
    // Frames n back to the first after parent were played on (consecutive), or to via: a jump's run.
    const Node& node = nodes_[n];
    std::uint32_t first = node.via != kNone ? node.via : n == from ? n : node.parent + 1;
    for (std::uint32_t f = n;; --f) {
      if (path.size() == max_frames) return false;
      path.push_back(f);
      if (f == first) break;
    }
    if (n == from && node.via == kNone) break;
    n = node.parent;
  }
  std::reverse(path.begin(), path.end());
  return true;
}

// A trace's cost is mostly the stray (on the default content's legs, a few seconds of playing
// against tens of seconds' worth of stray), which the landmarks' bounds of time alone hardly
// see: a trace settles about the same frames without them, and each costs less (two cache
// lines fewer; replayed legs, cold caches: trace p50 57-65 -> 40 us, p99 0.73-0.92 -> 0.59-0.62 ms).
void GraphSearch::aim_landmarks(std::uint32_t from, std::uint32_t to) {
  if (segment_ == nullptr) landmarks_.set_goal(from, to);
  else landmarks_.clear_goal();
}

bool GraphSearch::search(std::uint32_t from, std::uint32_t to, const BoardSegment* segment, std::size_t max_frames,
                         std::vector<std::uint32_t>& path) {
  path.clear();
  if (from >= nodes_.size() || to >= nodes_.size()) return false;
  set_segment(segment);
  from_ = from;
  next_epoch();
  bool found =
      costs_.both_ways ? search_both_ways(from, to, max_frames, path) : search_forward(from, to, max_frames, path);
  if (!found) path.clear();
  return found;
}

// A* from `from` to the goal.
bool GraphSearch::search_forward(std::uint32_t from, std::uint32_t to, std::size_t max_frames,
                                 std::vector<std::uint32_t>& path) {
  aim_landmarks(from, to);
  heap_.clear();
  label_start(from);
  heap_.push({nodes_[from].bound, from});
  std::size_t pops_left = pop_budget();
  while (!heap_.empty() && pops_left-- > 0) {
    auto [key, frame] = heap_.pop();
    const Node& node = nodes_[frame];
    if (key > node.cost + node.bound) continue;  // a stale entry
    if (frame == to) {
      last_cost_ = node.cost;
      return build_path(from, to, max_frames, path);
    }
    expand_forward(frame, to);
  }
  return false;
}

void GraphSearch::expand_forward(std::uint32_t frame, std::uint32_t goal) {
  // The jumps' landings and ends are scattered over the database: ask for their memory first,
  // so the cache misses overlap instead of following one another.
  std::uint32_t begin = frames_[frame].jumps, end = frames_[frame + 1].jumps;
  for (std::uint32_t e = begin; e < end; ++e) {
    std::uint32_t first = jumps_[e].to;
    __builtin_prefetch(&runs_[first]);
    __builtin_prefetch(&nodes_[frames_[first].run_end]);
    landmarks_.prefetch(frames_[first].run_end);
  }
  if (frames_[frame].next != kNone) relax_play(frame, goal);
  for (std::uint32_t e = begin; e < end; ++e) relax_jump(frame, jumps_[e], goal);
}

}  // namespace kiosk::planner
