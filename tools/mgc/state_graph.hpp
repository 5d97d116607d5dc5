// One state's motion graph: transition candidates under a threshold become jumps, natural
// successors join consecutive frames of a run, and the graph is pruned to its largest strongly
// connected component so playback never dead-ends (Kovar et al. 2002, section 3.3).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/result.hpp"
#include "mgc/distance.hpp"
#include "mgc/scc.hpp"

namespace kiosk::mgc {

struct ThresholdOptions {
  // Absolute threshold on the RMS joint distance per joint (metres); 0 = use `quantile`.
  double threshold_m = 0.0;
  // Default: this quantile of the state's candidate (local minimum) distances, so the threshold
  // follows the data (a calm guide and an animated one both get a usable graph).
  double quantile = 0.25;
};

// A jump between local frames of the state: after `from`, play `to`.
struct Transition {
  std::uint32_t from = 0, to = 0;
  float rms_m = 0;
  float yaw_rad = 0, offset_x_m = 0, offset_z_m = 0;  // destination -> source alignment
};

struct StateGraph {
  std::string state_name;
  double threshold_m = 0;
  std::size_t candidate_count = 0;
  std::vector<Transition> transitions;  // accepted (before pruning), local indices
  std::vector<char> in_graph;           // per local frame: in the largest SCC
  std::vector<Transition> kept;         // transitions with both ends in the SCC
  std::uint32_t kept_frames = 0;
};

// The threshold for `candidates`; an error naming the state (and a threshold that would work)
// when it leaves no transitions.
Result<double> choose_threshold(const std::vector<Candidate>& candidates, const ThresholdOptions& options,
                                const std::string& state_name);

// Each candidate (i, j) gives up to two jumps: i-1 -> j and j-1 -> i (when the source frame is in
// the same run as its window).
std::vector<Transition> transitions_under(const std::vector<Candidate>& candidates, double threshold_m,
                                          const StatePoses& poses);

// Natural edges (f -> f+1 inside a run) plus the transitions, as CSR over local frames.
CsrGraph build_graph(const StatePoses& poses, const std::vector<Transition>& transitions);

// Threshold, transitions, pruning: the whole graph of one state.
Result<StateGraph> build_state_graph(const std::vector<Candidate>& candidates, const StatePoses& poses,
                                     const ThresholdOptions& options, const std::string& state_name);

}  // namespace kiosk::mgc
