// performer --check: re-reads a dataset (the performer's own or a real capture) through the
// project's importers (dataset.toml, BVH, visitor track, Anvil/CSV) and measures what makes a
// capture usable as guide content: frames per state, planted-foot slide, joint ranges,
// fingertip-to-board distance during contact, whether far targets came with a step, and how
// the guide looks to a visitor (issue 22's view measures, view_check.hpp).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/result.hpp"
#include "dataset/dataset.hpp"
#include "skeleton/skeleton.hpp"

namespace kiosk::performer {

// One re-read take in the world frame (DESIGN.md §5), for the metrics and the contact sheet.
struct WorldTake {
  std::string name;
  Skeleton skeleton;
  double fps = 30;
  int frames = 0;
  std::vector<Eigen::Vector3f> positions;     // frame-major world joint positions, metres
  std::vector<Eigen::Quaternionf> rotations;  // frame-major world joint rotations (model, world frame)
  std::vector<std::string> states;            // per frame
  std::vector<bool> contact;                  // per frame
  std::vector<Eigen::Vector3d> visitor;       // per frame, world (empty when none)
  int fingertip = -1;
  const Eigen::Vector3f& at(int frame, int joint) const {
    return positions[static_cast<std::size_t>(frame) * skeleton.joint_count() + joint];
  }
};

struct CheckOptions {
  dataset::LoadOptions load;
  bool keep_takes = false;  // keep WorldTakes (for --sheet)
};

struct CheckResult {
  nlohmann::json report;
  dataset::Dataset dataset;
  std::vector<WorldTake> takes;
};

Result<CheckResult> check_dataset(const std::string& dataset_toml, const CheckOptions& options);

}  // namespace kiosk::performer
