// Head gaze over the captured head motion: toward the visitor between legs and toward the
// pointed spot during a leg, shared between neck (40 %) and head (60 %). The head stays within
// the neck's range (human-motion.md: rotation 70°, flexion 45° / extension 55°; one cone of 60°
// around the rest pose's head-on-chest keeps inside all of them), the gaze point moves on
// a critically damped spring, and the added turn changes no faster than max_speed, so the head
// turns like a person's rather than snapping.
//
// The face's forward axis in the head's frame is learnt once from the data: averaged over the
// frames, the head's rotation applied to this axis gives the body's facing.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <span>

#include "motion/motion_database.hpp"

namespace kiosk::planner {

struct GazeSettings {
  float max_angle_rad = 1.05f;  // 60°
  float neck_share = 0.4f;
  float halflife_s = 0.12f;       // of the gaze point's spring
  float blend_rate_per_s = 4.0f;  // how fast the gaze weight follows its goal
  float max_speed_rad_s = 4.0f;   // of the added turn (a fast head turn is 5–8 rad/s)
  float weight = 0.85f;           // how much of the turn toward the gaze point is added
};

class Gaze {
 public:
  Gaze() = default;
  // Finds neck and head ("Neck", "Head" by name, else the head end site's parents) and the
  // face's forward axis. Without a head the gaze does nothing.
  void init(const motion::MotionDatabase& db, GazeSettings settings = {});
  bool enabled() const { return head_ >= 0; }

  // Turns neck and head toward `target_world` (settings.weight, smoothed in). Reads and
  // writes local rotations; `model_rotations` / `model_positions` must be this pose's FK.
  // `jumped`: playback jumped this tick; the added turn then goes straight to what is wanted
  // for the new frame (the transition's blend, applied afterwards, smooths it), so the head
  // does not swing with the captured head and back at max_speed_rad_s.
  void apply(const Eigen::Vector3f& target_world, float dt_s, std::span<Eigen::Quaternionf> local,
             std::span<const Eigen::Vector3f> model_positions, std::span<const Eigen::Quaternionf> model_rotations,
             bool jumped = false);

  // After a transition's blend (which may turn the head further than apply() would): turns the
  // head back into its range on the chest. True when it changed the pose (FK is then stale).
  bool keep_head_in_range(std::span<Eigen::Quaternionf> local,
                          std::span<const Eigen::Quaternionf> model_rotations) const;

  // Where the face points for a head rotation (model space).
  Eigen::Vector3f face_forward(const Eigen::Quaternionf& head_rotation) const { return head_rotation * forward_local_; }

 private:
  GazeSettings settings_;
  Eigen::Quaternionf limit_to_neck_range(const Eigen::Quaternionf& turn, const Eigen::Quaternionf& head_world,
                                         const Eigen::Quaternionf& chest_world) const;

  int neck_ = -1;
  int head_ = -1;
  int chest_ = -1;                                     // the neck's parent
  Eigen::Vector3f applied_ = Eigen::Vector3f::Zero();  // last added turn, rotation vector
  Eigen::Vector3f forward_local_ = Eigen::Vector3f::UnitZ();
  Eigen::Vector3f point_ = Eigen::Vector3f::Zero();
  Eigen::Vector3f point_velocity_ = Eigen::Vector3f::Zero();
  bool point_valid_ = false;
  float weight_ = 0;
};

}  // namespace kiosk::planner
