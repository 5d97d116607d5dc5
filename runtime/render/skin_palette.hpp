// The Joints uniform block both skinned renderers draw from (the mannequin and a compiled
// character): the bind pose's inverse kept once, and per frame the palette
// skin(j) = T(position_world) R(rotation_world) R(bind_rotation)^-1 T(-bind_position) uploaded to
// binding 0 (std140, kMaxSkinJoints matrices). No allocation after init.
#pragma once

#include <Eigen/Geometry>
#include <span>
#include <vector>

#include "render/gl_util.hpp"
#include "render/gpu_types.hpp"

namespace kiosk::render {

class SkinPalette {
 public:
  // Needs a current GLES 3.0 context; the caller has checked the joint count against kMaxSkinJoints.
  void init(std::vector<Eigen::Vector3f> bind_positions_model,
            std::span<const Eigen::Quaternionf> bind_rotations_model);
  void upload(std::span<const Eigen::Vector3f> positions_world, std::span<const Eigen::Quaternionf> rotations_world);
  int joint_count() const { return static_cast<int>(bind_positions_.size()); }

 private:
  GlBuffer ubo_;
  std::vector<Eigen::Vector3f> bind_positions_;
  std::vector<Eigen::Quaternionf> bind_rotations_inverse_;
  std::vector<glm::mat4> palette_;  // one matrix per joint, sized once
};

}  // namespace kiosk::render
