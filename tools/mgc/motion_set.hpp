// MotionSet: every take of a capture session, in the world frame of DESIGN.md §5 at one frame
// rate, cut into runs (contiguous frames of one take with one state). The compiler's input;
// built from dataset.toml (dataset_import.hpp) or directly from clips (tests).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "core/result.hpp"
#include "skeleton/clip.hpp"

namespace kiosk::mgc {

struct Run {
  std::string take;               // source take name
  std::uint32_t first_frame = 0;  // into the MotionSet's frames
  std::uint32_t frame_count = 0;
  std::uint32_t source_first_frame = 0;  // frame index in the take (at the set's fps)
  int state = 0;
};

struct MotionSet {
  Skeleton skeleton;
  double fps = 30.0;
  int fingertip_joint = -1;
  std::vector<std::string> state_names;
  int explain_state = -1;
  float board_width_m = 1.2f, board_height_m = 0.9f, board_lower_edge_m = 0.9f;
  Eigen::Vector3f forward_axis_local{0, 0, 1};  // the root's forward axis (facing fallback)
  std::string left_hip_joint, right_hip_joint;  // facing from the hips when named (dataset roles)

  // Per frame (world frame, metres).
  std::vector<Eigen::Vector3f> root_world_m;
  std::vector<Eigen::Quaternionf> local_rotations;  // frame-major; joint 0 rotation is world
  std::vector<Eigen::Vector3f> visitor_world_m;
  std::vector<std::uint8_t> state;
  std::vector<std::uint8_t> contact;
  std::vector<Run> runs;
  std::vector<std::string> source_takes;  // names and files, for the build metadata
  int dropped_unlabelled_frames = 0;

  std::uint32_t frame_count() const { return static_cast<std::uint32_t>(root_world_m.size()); }
  int joint_count() const { return skeleton.joint_count(); }
  PoseView pose(std::uint32_t frame) const;
};

// Per-frame inputs of one take already in the world frame at the set's fps.
struct TakeFrames {
  std::string name;
  const Clip* clip = nullptr;                    // world frame
  std::vector<int> state;                        // per frame: index into state_names, -1 = unlabelled
  std::vector<std::uint8_t> contact;             // per frame, may be empty
  std::vector<Eigen::Vector3f> visitor_world_m;  // per frame, may be empty
};

// Appends a take: checks the skeleton matches the set's (names and parents; the first take sets
// it; its rest offsets stay the set's), drops unlabelled frames, and cuts runs where the state
// changes.
Status append_take(MotionSet& set, const TakeFrames& take);

// Brings a clip from capture coordinates into the world frame: p_world = R p + t for the root
// position, R * q for the root rotation (the rest of the skeleton follows through FK).
Clip transform_clip(const Clip& clip, const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation_m);

}  // namespace kiosk::mgc
