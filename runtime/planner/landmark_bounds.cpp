#include "planner/landmark_bounds.hpp"

#include <algorithm>
#include <functional>
#include <queue>

namespace kiosk::planner {
namespace {

// Stands for "unreachable": finite, so that a difference of two unreachables is 0, not NaN.
constexpr float kFar = 1.0e6f;

// A graph in compressed rows: the edges out of node n are [offset[n], offset[n + 1]).
struct Rows {
  std::vector<std::uint32_t> offset;
  std::vector<std::uint32_t> target;
  std::vector<float> cost;
};

struct Edge {
  std::uint32_t from, to;
  float cost;
};

// The relaxed graph's edges (see the header).
std::vector<Edge> relaxed_edges(const motion::MotionDatabase& db, std::span<const float> jump_costs, float dt_s) {
  std::vector<Edge> edges;
  edges.reserve(db.frame_count() + db.all_transitions().size());
  for (std::uint32_t f = 0; f < db.frame_count(); ++f) {
    if (auto next = db.next_frame(f)) edges.push_back({f, *next, dt_s});
    auto out = db.transitions(f);
    for (std::size_t k = 0; k < out.size(); ++k)
      edges.push_back({f, out[k].to_frame, jump_costs[db.first_transition(f) + k] + dt_s});
  }
  return edges;
}

Rows make_rows(std::size_t nodes, const std::vector<Edge>& edges, bool reversed) {
  Rows rows;
  rows.offset.assign(nodes + 1, 0);
  for (const Edge& e : edges) ++rows.offset[(reversed ? e.to : e.from) + 1];
  for (std::size_t n = 0; n < nodes; ++n) rows.offset[n + 1] += rows.offset[n];
  rows.target.resize(edges.size());
  rows.cost.resize(edges.size());
  std::vector<std::uint32_t> fill(rows.offset.begin(), rows.offset.end() - 1);
  for (const Edge& e : edges) {
    std::uint32_t slot = fill[reversed ? e.to : e.from]++;
    rows.target[slot] = reversed ? e.from : e.to;
    rows.cost[slot] = e.cost;
  }
  return rows;
}

// Cheapest cost from `source` to every node (kFar where unreachable).
std::vector<float> distances(const Rows& rows, std::uint32_t source) {
  std::vector<float> d(rows.offset.size() - 1, kFar);
  using Item = std::pair<float, std::uint32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  d[source] = 0.0f;
  queue.push({0.0f, source});
  // With the non-negative costs of a validated blob every edge pushes at most once; the budget
  // only stops a search that a negative cost would keep relabelling (and growing) forever.
  std::size_t pops_left = 8 * (d.size() + rows.cost.size()) + 64;
  while (!queue.empty() && pops_left-- > 0) {
    auto [c, n] = queue.top();
    queue.pop();
    if (c > d[n]) continue;
    for (std::uint32_t e = rows.offset[n]; e < rows.offset[n + 1]; ++e) {
      float next = c + rows.cost[e];
      if (next < d[rows.target[e]]) {
        d[rows.target[e]] = next;
        queue.push({next, rows.target[e]});
      }
    }
  }
  return d;
}

// The next landmark: the frame with jumps out that is farthest from every landmark so far
// (farthest-point selection spreads them over the graph and into every state's graph).
std::uint32_t farthest(const motion::MotionDatabase& db, const std::vector<float>& nearest) {
  std::uint32_t best = 0;
  float best_d = -1.0f;
  for (std::uint32_t f = 0; f < db.frame_count(); ++f)
    if (!db.transitions(f).empty() && nearest[f] > best_d) {
      best_d = nearest[f];
      best = f;
    }
  return best;
}

}  // namespace

LandmarkBounds::LandmarkBounds(const motion::MotionDatabase& db, std::span<const float> jump_costs, float dt_s,
                               int count) {
  std::size_t n = db.frame_count();
  auto edges = relaxed_edges(db, jump_costs, dt_s);
  Rows forward = make_rows(n, edges, false), backward = make_rows(n, edges, true);
  table_.assign(n, Row{});
  if (n == 0) return;
  std::vector<float> exact(n * 2 * kLandmarks, kFar);  // as table_, in seconds-equivalent
  std::vector<float> nearest = distances(forward, farthest(db, std::vector<float>(n, kFar)));
  for (int i = 0; i < std::min(count, kLandmarks); ++i) {
    std::uint32_t landmark = farthest(db, nearest);
    landmarks_.push_back(landmark);
    auto from = distances(forward, landmark), to = distances(backward, landmark);
    for (std::size_t f = 0; f < n; ++f) {
      exact[f * 2 * kLandmarks + i] = from[f];
      exact[f * 2 * kLandmarks + kLandmarks + i] = to[f];
      nearest[f] = i == 0 ? from[f] : std::min(nearest[f], from[f]);
    }
  }
  quantise(exact, dt_s);
}

void LandmarkBounds::quantise(const std::vector<float>& exact, float dt_s) {
  constexpr std::uint16_t kUnreachable = 0xffff;
  float largest = 0.0f;
  for (float d : exact)
    if (d < kFar) largest = std::max(largest, d);
  quantum_ = std::max(largest / (kUnreachable - 1), 1e-6f);
  scale_ = dt_s / (dt_s + 2.0f * quantum_);
  for (std::size_t f = 0; f < table_.size(); ++f)
    for (int i = 0; i < 2 * kLandmarks; ++i) {
      float d = exact[f * 2 * kLandmarks + i];
      table_[f].d[i] =
          d < kFar ? static_cast<std::uint16_t>(std::min<float>(d / quantum_, kUnreachable - 1)) : kUnreachable;
    }
}

float LandmarkBounds::bound_with(int i, std::uint32_t from, std::uint32_t goal) const {
  const Row &f = table_[from], &g = table_[goal];
  return std::max(from_landmark(g, i) - from_landmark(f, i), to_landmark(f, i) - to_landmark(g, i));
}

void LandmarkBounds::set_goal(std::uint32_t from, std::uint32_t goal) {
  int count = static_cast<int>(landmarks_.size());
  int order[kLandmarks];
  for (int i = 0; i < kLandmarks; ++i) order[i] = i;
  int active = std::min(kActive, count);
  in_use_ = active > 0;
  std::partial_sort(order, order + active, order + count,
                    [&](int a, int b) { return bound_with(a, from, goal) > bound_with(b, from, goal); });
  for (int k = 0; k < kActive; ++k) {
    // Fewer landmarks than kActive: the others bound nothing (0 or less).
    active_[k] = k < active ? order[k] : 0;
    goal_from_[k] = k < active ? from_landmark(table_[goal], active_[k]) : 0.0f;
    goal_to_[k] = k < active ? to_landmark(table_[goal], active_[k]) : kFar;
    start_from_[k] = k < active ? from_landmark(table_[from], active_[k]) : kFar;
    start_to_[k] = k < active ? to_landmark(table_[from], active_[k]) : 0.0f;
  }
}

}  // namespace kiosk::planner
