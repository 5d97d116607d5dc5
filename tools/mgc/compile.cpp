// The compiler pipeline: states -> graphs, per-frame features, quantisation, blob sections.
#include "mgc/compile.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "mgc/blob_layout.hpp"

namespace kiosk::mgc {

std::vector<Eigen::Vector3f> world_joint_positions(const MotionSet& set) {
  const auto joints = static_cast<std::size_t>(set.joint_count());
  std::vector<Eigen::Vector3f> out(set.frame_count() * joints);
  std::vector<Eigen::Quaternionf> rotations(joints);
  for (std::uint32_t f = 0; f < set.frame_count(); ++f)
    local_to_model(set.skeleton, set.pose(f), std::span(out).subspan(f * joints, joints), rotations);
  return out;
}

Result<std::vector<double>> joint_weights(const Skeleton& skeleton, const std::map<std::string, double>& by_name) {
  std::vector<double> w(static_cast<std::size_t>(skeleton.joint_count()), 1.0);
  for (const auto& [name, value] : by_name) {
    auto j = skeleton.find(name);
    if (!j) return make_error("joint weight for \"" + name + "\": no such joint in the skeleton");
    if (!(value >= 0)) return make_error("joint weight for \"" + name + "\": must be >= 0");
    w[static_cast<std::size_t>(*j)] = value;
  }
  return w;
}

StatePoses state_poses(const MotionSet& set, const std::vector<Eigen::Vector3f>& positions,
                       const std::vector<std::uint32_t>& frames, const std::vector<double>& weights) {
  std::vector<int> used;
  for (std::size_t j = 0; j < weights.size(); ++j)
    if (weights[j] > 0) used.push_back(static_cast<int>(j));
  const int m = static_cast<int>(used.size());
  const auto n = static_cast<Eigen::Index>(frames.size());
  const auto joints = static_cast<std::size_t>(set.joint_count());
  StatePoses p;
  p.sqrt_weights.resize(m);
  for (int q = 0; q < m; ++q)
    p.sqrt_weights[q] = std::sqrt(weights[static_cast<std::size_t>(used[static_cast<std::size_t>(q)])]);
  p.positions.resize(n, 3 * m);
  for (Eigen::Index r = 0; r < n; ++r)
    for (int q = 0; q < m; ++q) {
      const Eigen::Vector3f& x = positions[frames[static_cast<std::size_t>(r)] * joints +
                                           static_cast<std::size_t>(used[static_cast<std::size_t>(q)])];
      for (int axis = 0; axis < 3; ++axis) p.positions(r, axis * m + q) = p.sqrt_weights[q] * double(x[axis]);
    }
  // Runs: consecutive global frames of the same run.
  p.segment_begin.resize(frames.size());
  p.segment_end.resize(frames.size());
  std::vector<std::uint32_t> run_of(set.frame_count());
  for (std::uint32_t r = 0; r < set.runs.size(); ++r)
    for (std::uint32_t f = 0; f < set.runs[r].frame_count; ++f) run_of[set.runs[r].first_frame + f] = r;
  std::size_t begin = 0;
  for (std::size_t i = 0; i <= frames.size(); ++i) {
    const bool boundary = i == frames.size() ||
                          (i > begin && (run_of[frames[i]] != run_of[frames[i - 1]] || frames[i] != frames[i - 1] + 1));
    if (!boundary) continue;
    for (std::size_t k = begin; k < i; ++k) {
      p.segment_begin[k] = static_cast<std::uint32_t>(begin);
      p.segment_end[k] = static_cast<std::uint32_t>(i);
    }
    begin = i;
  }
  return p;
}

namespace {

// Facing from the hips (or shoulders) when the skeleton names a left/right pair, else from the
// root's forward axis. forward = (left - right) x up: a person facing +z has their left at +x.
std::vector<float> facing_yaw(const MotionSet& set, const std::vector<Eigen::Vector3f>& positions) {
  static const char* kPairs[][2] = {{"LeftUpLeg", "RightUpLeg"}, {"UpperLeg_L", "UpperLeg_R"},
                                    {"LHipJoint", "RHipJoint"},  {"lhip", "rhip"},
                                    {"thigh_l", "thigh_r"},      {"LeftHip", "RightHip"},
                                    {"LeftArm", "RightArm"},     {"UpperArm_L", "UpperArm_R"}};
  int left = -1, right = -1;
  if (auto l = set.skeleton.find(set.left_hip_joint), r = set.skeleton.find(set.right_hip_joint); l && r)
    left = *l, right = *r;
  for (auto& pair : kPairs) {
    if (left >= 0) break;
    auto l = set.skeleton.find(pair[0]), r = set.skeleton.find(pair[1]);
    if (l && r) {
      left = *l, right = *r;
      break;
    }
  }
  const auto joints = static_cast<std::size_t>(set.joint_count());
  std::vector<float> yaw(set.frame_count());
  for (std::uint32_t f = 0; f < set.frame_count(); ++f) {
    Eigen::Vector3f forward;
    if (left >= 0) {
      const Eigen::Vector3f side = positions[f * joints + static_cast<std::size_t>(left)] -
                                   positions[f * joints + static_cast<std::size_t>(right)];
      forward = side.cross(Eigen::Vector3f::UnitY());
    } else {
      forward = set.local_rotations[f * joints] * set.forward_axis_local;
    }
    yaw[f] = std::atan2(forward.x(), forward.z());
  }
  return yaw;
}

Result<StateResult> compile_state(const MotionSet& set, const std::vector<Eigen::Vector3f>& positions,
                                  const std::vector<double>& weights, int state, const CompileOptions& options) {
  StateResult r;
  r.name = set.state_names[static_cast<std::size_t>(state)];
  for (std::uint32_t f = 0; f < set.frame_count(); ++f)
    if (set.state[f] == state) r.frames.push_back(f);
  if (r.frames.empty()) return make_error("state \"" + r.name + "\" has no frames in any take");
  const auto t0 = std::chrono::steady_clock::now();
  const StatePoses poses = state_poses(set, positions, r.frames, weights);
  DistanceStats stats;
  const std::vector<Candidate> candidates = find_local_minima(poses, options.distance, &stats);
  r.distance_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.pairs = stats.pairs_evaluated;
  auto graph = build_state_graph(candidates, poses, options.threshold, r.name);
  if (!graph) return graph.error();
  r.graph = std::move(*graph);
  return r;
}

}  // namespace

Result<Compiled> compile(const MotionSet& set, const CompileOptions& options) {
  if (set.frame_count() == 0) return make_error("no frames: every take is empty or unlabelled");
  if (set.fingertip_joint < 0 || set.fingertip_joint >= set.joint_count())
    return make_error("the fingertip joint is not in the skeleton");
  auto weights = joint_weights(set.skeleton, options.joint_weights);
  if (!weights) return weights.error();
  const std::vector<Eigen::Vector3f> positions = world_joint_positions(set);
  Compiled out;
  const auto step = [&](const std::string& text) {
    if (options.on_step) options.on_step(text);
  };
  const int states = static_cast<int>(set.state_names.size());
  for (int s = 0; s < states; ++s) {
    step("state " + set.state_names[static_cast<std::size_t>(s)] + " (" + std::to_string(s + 1) + "/" +
         std::to_string(states) + ")");
    auto state = compile_state(set, positions, *weights, s, options);
    if (!state) return state.error();
    out.states.push_back(std::move(*state));
  }
  step("quantising");
  out.packed = quantise(set, options.quantise);
  step("writing the blob");
  LayoutInputs in{set, positions, facing_yaw(set, positions), out.states, out.packed, options};
  auto blob = lay_out_blob(in);
  if (!blob) return blob.error();
  out.blob = std::move(*blob);
  out.report = build_report(in, out.blob.size());
  return out;
}

}  // namespace kiosk::mgc
