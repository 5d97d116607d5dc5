// The joint hierarchy shared by capture import, the motion blob and the renderer: names,
// parents (a parent always precedes its child), rest offsets, and which joints are end sites
// (BVH "End Site": a point such as the fingertip, with no rotation of its own).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/result.hpp"

namespace kiosk {

struct Skeleton {
  std::vector<std::string> names;             // unique; end sites are named "<parent>_end" unless
                                              // the source names them
  std::vector<int> parents;                   // -1 for the root (joint 0); parents[i] < i
  std::vector<Eigen::Vector3f> rest_offsets;  // metres, in the parent's frame
  std::vector<bool> is_end_site;

  int joint_count() const { return static_cast<int>(names.size()); }
  std::optional<int> find(std::string_view name) const;

  // Checks sizes agree, names are unique and non-empty, the root is joint 0 with parent -1,
  // every parent precedes its child, and end sites have no children.
  Status validate() const;
};

// One pose: the root's position (metres, in the frame of the clip) and every joint's local
// rotation (end sites carry identity).
struct PoseView {
  Eigen::Vector3f root_position;
  std::span<const Eigen::Quaternionf> local_rotations;  // one per joint
};

// Forward kinematics, local -> model space, without allocating: out_positions and
// out_rotations must have joint_count() elements each.
void local_to_model(const Skeleton& skeleton, const PoseView& pose, std::span<Eigen::Vector3f> out_positions,
                    std::span<Eigen::Quaternionf> out_rotations);

}  // namespace kiosk
