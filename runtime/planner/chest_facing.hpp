// Where the guide's chest faces in a set of frames: its position and horizontal forward
// direction in the world frame, worked out once (FK per frame) so that a choice of frame by the
// visitor's direction costs a scan, not a decode. The chest is the neck's parent (the joint the
// arms' chains hang from); its forward axis in its own frame is the rest pose's
// (rest_forward_local). Used for the talk between legs (LegPlanner) and the greeting's first
// frame (GuidePlayer). Allocates in the constructor only.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "motion/motion_database.hpp"

namespace kiosk::planner {

class ChestFacing {
 public:
  ChestFacing() = default;
  ChestFacing(const motion::MotionDatabase& db, std::span<const std::uint32_t> frames);

  bool empty() const { return frames_.empty(); }
  std::size_t size() const { return frames_.size(); }
  std::uint32_t frame(std::size_t i) const { return frames_[i]; }
  // Horizontal angle (radians, 0..pi) between frame i's chest forward and the direction from
  // its chest to `target_world`.
  float angle_to(std::size_t i, const Eigen::Vector3f& target_world) const;

 private:
  std::vector<std::uint32_t> frames_;
  std::vector<Eigen::Vector2f> chest_xz_, forward_xz_;
};

// The chest joint: the parent of the head's parent ("Head" by name), or -1.
int find_chest_joint(const Skeleton& skeleton);

// The body's forward axis in `joint`'s own frame at the rest pose (upright, head straight): the
// root's forward learnt from the data (averaged over frames, the root's rotation applied to it
// gives GFAC, the facing the capture recorded), carried to `joint` by the rest pose. Learning it
// at the head or the chest instead takes in their average turn on the body (toward the board
// and the visitor: ~40° for the head on the default content).
Eigen::Vector3f rest_forward_local(const motion::MotionDatabase& db, int joint);

}  // namespace kiosk::planner
