// A motion clip in memory: a skeleton plus frames of root position and local joint rotations at
// a fixed rate. What capture import produces and what the motion-graph compiler consumes.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "skeleton/skeleton.hpp"

namespace kiosk {

struct Clip {
  Skeleton skeleton;
  double fps = 30.0;
  std::vector<Eigen::Vector3f> root_positions;      // metres, one per frame
  std::vector<Eigen::Quaternionf> local_rotations;  // frame-major: frame * joint_count + joint

  int frame_count() const { return static_cast<int>(root_positions.size()); }
  double duration_s() const { return frame_count() > 1 ? (frame_count() - 1) / fps : 0.0; }
  PoseView pose(int frame) const;
};

// Resamples to `target_fps` (linear for the root, slerp for rotations), keeping the duration.
Clip resample(const Clip& clip, double target_fps);

}  // namespace kiosk
