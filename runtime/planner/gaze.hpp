// Head gaze over the captured head motion: toward the visitor between legs and toward the
// pointed spot during a leg, shared between neck (40 %) and head (60 %). The head stays within
// the neck's range (human-motion.md: rotation 70°, flexion 45° / extension 55°; one cone of 60°
// around the rest pose's head-on-chest keeps inside all of them), the gaze point moves on
// a critically damped spring, and the added turn changes no faster than max_speed, so the head
// turns like a person's rather than snapping.
//
// The face's forward axis in the head's frame is the rest pose's (rest_forward_local: learnt at
// the root, whose rotation gives the recorded facing; learnt at the head it took in the head's
// average turn toward the board, and the "gaze on the visitor" was ~40° off their face).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <span>
#include <vector>

#include "motion/motion_database.hpp"

namespace kiosk::planner {

struct GazeSettings {
  float max_angle_rad = 1.05f;  // 60°
  float neck_share = 0.4f;
  float halflife_s = 0.12f;       // of the gaze point's spring
  float blend_rate_per_s = 4.0f;  // how fast the gaze weight follows its goal
  float max_speed_rad_s = 4.0f;   // of the added turn (a fast head turn is 5–8 rad/s)
  float weight = 0.85f;           // how much of the turn toward the gaze point is added
  // ... when looking at the visitor (talking between legs, greeting, idle): all of it, so that
  // the gaze is on their face (issue 22: within 15° of it).
  float visitor_weight = 1.0f;
  // While looking at the visitor the trunk turns too (turn_trunk), about the vertical, shared
  // evenly by the joints between the root and the chest: at most trunk_max_rad (the trunk's
  // axial rotation, human-motion.md: ~35°), no faster than trunk_speed_rad_s.
  float trunk_max_rad = 0.6f;
  float trunk_speed_rad_s = 1.5f;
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
  // does not swing with the captured head and back at max_speed_rad_s. `at_visitor`: the target
  // is the visitor's face (settings.visitor_weight).
  void apply(const Eigen::Vector3f& target_world, float dt_s, std::span<Eigen::Quaternionf> local,
             std::span<const Eigen::Vector3f> model_positions, std::span<const Eigen::Quaternionf> model_rotations,
             bool jumped = false, bool at_visitor = false);

  // Turns the trunk (the joints from the root's child to the chest) toward `target_world` about
  // the vertical when `at_visitor`, back to the captured trunk otherwise, at a bounded speed;
  // before the arm's IK (which then aims from the turned chest). Also at a jump (turned at once
  // there, the chest swung the IK'd arm round at 13-22 rad/s). True when it changed the pose
  // (FK is then stale).
  bool turn_trunk(const Eigen::Vector3f& target_world, float dt_s, std::span<Eigen::Quaternionf> local,
                  std::span<const Eigen::Vector3f> model_positions, std::span<const Eigen::Quaternionf> model_rotations,
                  bool at_visitor);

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
  std::vector<int> trunk_;  // root's child ... chest, top down
  Eigen::Vector3f chest_forward_local_ = Eigen::Vector3f::UnitZ();
  float trunk_yaw_ = 0;  // the added turn now
  Eigen::Vector3f point_ = Eigen::Vector3f::Zero();
  Eigen::Vector3f point_velocity_ = Eigen::Vector3f::Zero();
  bool point_valid_ = false;
  float weight_ = 0;
};

}  // namespace kiosk::planner
