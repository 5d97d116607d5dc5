// Kovar's windowed point-cloud frame distance for one state, and its local minima.
//
// Frames of a state are rows of a pose matrix: every weighted joint's position (world/board
// frame, metres). The window distance of (i, j) is
//     W(i, j) = sum_{t<k} sum_joints w |p_{i+t} - p_{j+t}|^2      (board frame, the default)
// or, with 2-D alignment, the same after the best rotation about +y and x/z translation of the
// j-window onto the i-window (Kovar et al. 2002, closed form with atan2).
// Because |a - b|^2 = |a|^2 + |b|^2 - 2 a.b, a tile of W is one Gram matrix (an Eigen product,
// in double) plus running sums along its diagonals; tiles are independent, so threads share
// them and memory stays at a few tiles. Local minima of W (8-neighbourhood) off the diagonal
// band are the transition candidates. A plain per-pair reference is kept for tests and the
// benchmark.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace kiosk::mgc {

struct DistanceOptions {
  int window_frames = 10;   // k; also the transition's blend length
  int min_jump_frames = 0;  // |i - j| below this is not a transition; 0 = window_frames
  bool align_2d = false;    // Kovar's rotation about +y + x/z translation per pair
  int threads = 0;          // 0 = std::thread::hardware_concurrency()
  int tile = 384;           // rows/columns of W per tile
  // Candidates above this RMS distance are dropped while scanning (keeps memory bounded).
  double max_candidate_rms_m = 1.0;
};

// Rows = frames of one state in order; per frame, `segment_end` is the local index one past
// the end of its run, `segment_begin` the first local index of its run.
struct StatePoses {
  Eigen::MatrixXd positions;     // n × 3m: [x_0..x_{m-1} y_0.. z_0..], multiplied by sqrt(w)
  Eigen::VectorXd sqrt_weights;  // m
  std::vector<std::uint32_t> segment_begin;
  std::vector<std::uint32_t> segment_end;
  int rows() const { return static_cast<int>(positions.rows()); }
  int joints() const { return static_cast<int>(sqrt_weights.size()); }
  double weight_sum() const { return sqrt_weights.squaredNorm(); }
};

// A local minimum of W at (i, j), i < j: windows starting at local frames i and j.
struct Candidate {
  std::uint32_t i = 0, j = 0;
  float rms_m = 0;    // sqrt(W / (k * sum w)): RMS joint distance per joint
  float yaw_rad = 0;  // alignment taking the j-window onto the i-window (0 in board mode)
  float offset_x_m = 0, offset_z_m = 0;
};

struct DistanceStats {
  std::uint64_t pairs_evaluated = 0;
  int tiles = 0;
  int threads_used = 0;
};

// All local minima of W with j - i >= min_jump and both windows inside one run.
std::vector<Candidate> find_local_minima(const StatePoses& poses, const DistanceOptions& options,
                                         DistanceStats* stats = nullptr);

// Plain per-pair W(i, j) straight from the coordinates (reference for tests and benchmarks).
// With align_2d, also returns the alignment through yaw/offset outputs.
double reference_window_distance(const StatePoses& poses, int i, int j, int window, bool align_2d,
                                 double* yaw_rad = nullptr, double* offset_x_m = nullptr, double* offset_z_m = nullptr);

// Plain reference of find_local_minima on the first `limit` frames (O(n^2 k m)).
std::vector<Candidate> reference_local_minima(const StatePoses& poses, const DistanceOptions& options, int limit);

}  // namespace kiosk::mgc
