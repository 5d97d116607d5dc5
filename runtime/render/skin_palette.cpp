#include "render/skin_palette.hpp"

#include "render/character_shaders.hpp"

namespace kiosk::render {

void SkinPalette::init(std::vector<Eigen::Vector3f> bind_positions_model,
                       std::span<const Eigen::Quaternionf> bind_rotations_model) {
  glBindBuffer(GL_UNIFORM_BUFFER, ubo_.create());
  glBufferData(GL_UNIFORM_BUFFER, kMaxSkinJoints * sizeof(glm::mat4), nullptr, GL_DYNAMIC_DRAW);
  glBindBuffer(GL_UNIFORM_BUFFER, 0);
  bind_positions_ = std::move(bind_positions_model);
  bind_rotations_inverse_.clear();
  for (const auto& q : bind_rotations_model) bind_rotations_inverse_.push_back(q.conjugate());
  palette_.assign(bind_positions_.size(), glm::mat4(1.0f));
}

void SkinPalette::upload(std::span<const Eigen::Vector3f> positions_world,
                         std::span<const Eigen::Quaternionf> rotations_world) {
  for (std::size_t j = 0; j < bind_positions_.size(); ++j) {
    const Eigen::Matrix3f r = (rotations_world[j] * bind_rotations_inverse_[j]).toRotationMatrix();
    palette_[j] = rigid_matrix(r, positions_world[j] - r * bind_positions_[j]);
  }
  glBindBuffer(GL_UNIFORM_BUFFER, ubo_.id());
  glBufferSubData(GL_UNIFORM_BUFFER, 0, static_cast<GLsizeiptr>(palette_.size() * sizeof(glm::mat4)), palette_.data());
  glBindBufferBase(GL_UNIFORM_BUFFER, 0, ubo_.id());
}

}  // namespace kiosk::render
