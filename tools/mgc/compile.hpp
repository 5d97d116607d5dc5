// The motion-graph compiler's pipeline on a MotionSet: per state, pose matrix -> windowed
// distance minima -> threshold -> transitions -> SCC pruning; per frame, features; rotations
// quantised; everything laid out as motion.blob sections; and the build report.
#pragma once

#include <cstddef>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/result.hpp"
#include "mgc/distance.hpp"
#include "mgc/motion_set.hpp"
#include "mgc/quantise.hpp"
#include "mgc/state_graph.hpp"

namespace kiosk::mgc {

struct CompileOptions {
  DistanceOptions distance;
  ThresholdOptions threshold;
  QuantiseOptions quantise;
  std::map<std::string, double> joint_weights;  // joint name -> weight (others 1; 0 excludes)
  std::uint64_t content_version = 1;
  std::string metadata_note;  // e.g. the dataset file, kept in META
  // Told each step of the work ("state explain (2/4)", "quantising", "writing"): mgc's
  // progress line on a terminal. May be empty.
  std::function<void(const std::string& step)> on_step;
};

struct StateResult {
  std::string name;
  std::vector<std::uint32_t> frames;  // global frame indices, ascending
  StateGraph graph;
  double distance_seconds = 0;
  std::uint64_t pairs = 0;
};

struct Compiled {
  std::vector<std::byte> blob;
  nlohmann::json report;  // the keys of issue 4 plus details; build_seconds by caller
  std::vector<StateResult> states;
  PackedFrames packed;
};

// Joint positions in the world frame, frame-major (frame * joints + joint).
std::vector<Eigen::Vector3f> world_joint_positions(const MotionSet& set);

// One state's pose matrix (rows = its frames) with run boundaries.
StatePoses state_poses(const MotionSet& set, const std::vector<Eigen::Vector3f>& positions,
                       const std::vector<std::uint32_t>& frames, const std::vector<double>& weights);

// Per-joint weights from names (default 1).
Result<std::vector<double>> joint_weights(const Skeleton& skeleton, const std::map<std::string, double>& by_name);

Result<Compiled> compile(const MotionSet& set, const CompileOptions& options);

}  // namespace kiosk::mgc
