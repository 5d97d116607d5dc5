// Thresholds, transitions and SCC pruning of one state's graph.
#include "mgc/state_graph.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace kiosk::mgc {

namespace {

std::string metres(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4f m", v);
  return buf;
}

double quantile_of(std::vector<float> values, double q) {
  std::sort(values.begin(), values.end());
  const double pos = std::clamp(q, 0.0, 1.0) * static_cast<double>(values.size() - 1);
  return values[static_cast<std::size_t>(std::llround(pos))];
}

}  // namespace

Result<double> choose_threshold(const std::vector<Candidate>& candidates, const ThresholdOptions& options,
                                const std::string& state_name) {
  if (candidates.empty())
    return make_error("state \"" + state_name +
                      "\": no transition candidates (no local minimum of the frame distance): too few frames "
                      "for the window, or every run shorter than it");
  std::vector<float> values;
  values.reserve(candidates.size());
  for (const Candidate& c : candidates) values.push_back(c.rms_m);
  if (options.threshold_m <= 0) return quantile_of(values, options.quantile);
  const double threshold = options.threshold_m;
  const auto under = std::count_if(values.begin(), values.end(), [&](float v) { return v <= threshold; });
  if (under > 0) return threshold;
  const double smallest = *std::min_element(values.begin(), values.end());
  const double suggested = quantile_of(values, ThresholdOptions{}.quantile);
  const auto at_suggested = std::count_if(values.begin(), values.end(), [&](float v) { return v <= suggested; });
  return make_error("state \"" + state_name + "\": threshold " + metres(threshold) +
                    " gives no transitions; the closest candidate is at " + metres(smallest) +
                    ", so a threshold of at least " + metres(smallest) + " gives some; " + metres(suggested) +
                    " (the default, quantile 0.25 of the candidates) gives " + std::to_string(at_suggested) +
                    " candidate pairs");
}

std::vector<Transition> transitions_under(const std::vector<Candidate>& candidates, double threshold_m,
                                          const StatePoses& poses) {
  std::vector<Transition> out;
  for (const Candidate& c : candidates) {
    if (c.rms_m > threshold_m) continue;
    if (poses.segment_begin[c.i] < c.i) out.push_back({c.i - 1, c.j, c.rms_m, c.yaw_rad, c.offset_x_m, c.offset_z_m});
    if (poses.segment_begin[c.j] < c.j) {
      // The inverse alignment: (R(yaw), t)^-1 = (R(-yaw), -R(-yaw) t).
      const float ct = std::cos(c.yaw_rad), st = std::sin(c.yaw_rad);
      const float ix = -(ct * c.offset_x_m - st * c.offset_z_m), iz = -(st * c.offset_x_m + ct * c.offset_z_m);
      out.push_back({c.j - 1, c.i, c.rms_m, -c.yaw_rad, ix, iz});
    }
  }
  std::sort(out.begin(), out.end(),
            [](const Transition& a, const Transition& b) { return a.from != b.from ? a.from < b.from : a.to < b.to; });
  return out;
}

CsrGraph build_graph(const StatePoses& poses, const std::vector<Transition>& transitions) {
  const auto n = static_cast<std::uint32_t>(poses.rows());
  CsrGraph g;
  g.offsets.assign(n + 1, 0);
  for (std::uint32_t f = 0; f + 1 < n; ++f)
    if (poses.segment_end[f] > f + 1) ++g.offsets[f + 1];
  for (const Transition& t : transitions) ++g.offsets[t.from + 1];
  for (std::uint32_t f = 0; f < n; ++f) g.offsets[f + 1] += g.offsets[f];
  g.targets.resize(g.offsets[n]);
  std::vector<std::uint32_t> fill(g.offsets.begin(), g.offsets.end() - 1);
  for (std::uint32_t f = 0; f + 1 < n; ++f)
    if (poses.segment_end[f] > f + 1) g.targets[fill[f]++] = f + 1;
  for (const Transition& t : transitions) g.targets[fill[t.from]++] = t.to;
  return g;
}

Result<StateGraph> build_state_graph(const std::vector<Candidate>& candidates, const StatePoses& poses,
                                     const ThresholdOptions& options, const std::string& state_name) {
  StateGraph out;
  out.state_name = state_name;
  out.candidate_count = candidates.size();
  auto threshold = choose_threshold(candidates, options, state_name);
  if (!threshold) return threshold.error();
  out.threshold_m = *threshold;
  out.transitions = transitions_under(candidates, out.threshold_m, poses);
  if (out.transitions.empty())
    return make_error("state \"" + state_name + "\": threshold " + metres(out.threshold_m) +
                      " gives candidates but no transition (each lies at the start of a run); raise the threshold");
  out.in_graph = largest_component_mask(build_graph(poses, out.transitions));
  for (const Transition& t : out.transitions)
    if (out.in_graph[t.from] && out.in_graph[t.to]) out.kept.push_back(t);
  out.kept_frames = static_cast<std::uint32_t>(std::count(out.in_graph.begin(), out.in_graph.end(), 1));
  return out;
}

}  // namespace kiosk::mgc
