// Whether the guide faces the visitor: its chest turned toward the visitor's head (horizontal
// angle) and its head aimed at the visitor's face. The body's forward direction comes from the
// rest pose (the feet, heel to toe, as the mannequin's), carried by the chest's and the head's
// model rotations.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <span>

#include "core/result.hpp"
#include "skeleton/skeleton.hpp"

namespace kiosk::eval {

struct FacingLimits {
  float chest_deg = 45;  // the chest's forward within this of the visitor's head (horizontal)
  // The head's forward within this of the face: the eyes (not modelled) turn about ±15° more
  // than the head, so a head aimed this close has the gaze on the face.
  float gaze_deg = 15;
};

class BodyFacing {
 public:
  // Needs a chest (the joint the arms' chains hang from: a collar's or shoulder's parent) and
  // a head joint; errors name what is missing.
  static Result<BodyFacing> make(const Skeleton& skeleton);

  // Horizontal angle (degrees) between the chest's forward and the direction to `target`.
  float chest_angle_deg(std::span<const Eigen::Vector3f> positions, std::span<const Eigen::Quaternionf> rotations,
                        const Eigen::Vector3f& target) const;
  // Angle (degrees) between the head's forward and the direction from the head to `target`.
  float head_angle_deg(std::span<const Eigen::Vector3f> positions, std::span<const Eigen::Quaternionf> rotations,
                       const Eigen::Vector3f& target) const;
  bool faces(std::span<const Eigen::Vector3f> positions, std::span<const Eigen::Quaternionf> rotations,
             const Eigen::Vector3f& visitor_head, const FacingLimits& limits = {}) const;

  int chest() const { return chest_; }
  int head() const { return head_; }

 private:
  int chest_ = -1, head_ = -1;
  Eigen::Vector3f chest_forward_local_ = Eigen::Vector3f::UnitZ();  // in the chest's model frame at rest
  Eigen::Vector3f head_forward_local_ = Eigen::Vector3f::UnitZ();
};

}  // namespace kiosk::eval
