// Joint-range measures computed from a re-read take (model-space joint positions and
// rotations), compared with the active ranges of human-motion.md. Every measure needs joints
// named in dataset.toml [skeleton.joints]; measures whose joints are not mapped are skipped
// (and listed as skipped). Angles that positions define (elbow, knee, hip, shoulder, wrist,
// finger, ankle) come from positions, so they do not depend on a skeleton's rest convention;
// neck and trunk come from the rotation between the segments, split into twist about the
// segment's rest axis and swing.
#pragma once

#include <Eigen/Geometry>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "dataset/dataset.hpp"
#include "skeleton/skeleton.hpp"

namespace kiosk::performer {

struct LimitStat {
  double limit_deg = 0;
  double max_deg = -1e9;  // the largest value seen (signed as the measure defines)
  long violations = 0;    // frames beyond limit + tolerance
  std::string worst_at;   // "take:frame" of max_deg
};

class JointLimitCheck {
 public:
  JointLimitCheck(const dataset::Dataset& dataset, const Skeleton& skeleton);
  void set_frame(const std::string& take, int frame) { where_ = take + ":" + std::to_string(frame); }
  void add_frame(std::span<const Eigen::Vector3f> positions, std::span<const Eigen::Quaternionf> rotations);
  long violations() const;
  const std::map<std::string, LimitStat>& stats() const { return stats_; }
  const std::vector<std::string>& skipped() const { return skipped_; }

  const Skeleton& skeleton() const { return skeleton_; }
  static constexpr double kToleranceDeg = 1.0;

 private:
  int joint(const std::string& role);  // -1 when unmapped or unknown
  void record(const std::string& name, double value_deg, double limit_deg);

  Skeleton skeleton_;
  const dataset::Dataset& dataset_;
  std::map<std::string, int> joints_;
  std::map<std::string, LimitStat> stats_;
  std::vector<std::string> skipped_;
  std::vector<Eigen::Vector3f> rest_;  // rest-pose model positions
  std::span<const Eigen::Vector3f> p_;
  std::span<const Eigen::Quaternionf> q_;
  bool first_ = true;
  std::string where_;

  void arm(bool left);
  void leg(bool left);
  void trunk_and_neck();
  void hand();
};

}  // namespace kiosk::performer
