// A capture clip put on the stage: read through tools/capture, its units guessed (or given),
// placed in the world frame of DESIGN.md §5 (feet on the floor, at a spot in front of the wall,
// turned by a yaw), posed per frame in world space for the renderer, with a standing bind
// pose (frame 0) for the mannequin and the pointing fingertip found by name.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "core/result.hpp"
#include "skeleton/clip.hpp"

namespace kiosk::preview {

struct StageOptions {
  double scale = 0;                     // file units -> metres; 0 guesses from the height
  Eigen::Vector2f at_xz{1.75f, 0.45f};  // where the first frame's root stands (x, z)
  float yaw_deg = 0;                    // turn about +y after placing
};

struct StagedClip {
  Clip clip;
  double scale_used = 1;
  std::string scale_reason;
  int fingertip = -1;                           // joint index of the pointing tip, -1 if none
  std::vector<Eigen::Vector3f> bind_positions;  // frame 0, model space (root at origin)
  std::vector<Eigen::Quaternionf> bind_rotations;
};

Result<StagedClip> stage_bvh(const std::string& path, const StageOptions& options);

// World-space joint transforms of one frame (out vectors sized joint_count()).
void pose_in_world(const StagedClip& staged, const StageOptions& options, int frame,
                   std::vector<Eigen::Vector3f>& positions, std::vector<Eigen::Quaternionf>& rotations);

}  // namespace kiosk::preview
