// What the renderer hands to the GPU is GLM: the clip matrix, the skinning palette, the mouth's
// model matrix, colours and the light. Eigen stays the numeric side (poses, the homography
// solve); the bridge between the two is here and nowhere else. GLM's column-major mat4 has the
// std140 layout of a GLSL mat4 (four vec4 columns, 16-byte aligned), so a palette of them is
// the `Joints` uniform block byte for byte.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace kiosk::render {

static_assert(sizeof(glm::mat4) == 64, "std140 mat4: four vec4 columns");
static_assert(sizeof(glm::mat4[2]) == 128, "std140 array of mat4: stride 64");
static_assert(sizeof(glm::vec3) == 12, "glUniform3fv reads three floats");

inline glm::vec3 to_glm(const Eigen::Vector3f& v) { return {v.x(), v.y(), v.z()}; }

// The rigid transform T(t) R as a column-major 4x4.
inline glm::mat4 rigid_matrix(const Eigen::Matrix3f& r, const Eigen::Vector3f& t) {
  glm::mat4 m(1.0f);
  for (int c = 0; c < 3; ++c)
    for (int row = 0; row < 3; ++row) m[c][row] = r(row, c);
  m[3] = glm::vec4(to_glm(t), 1.0f);
  return m;
}

}  // namespace kiosk::render
