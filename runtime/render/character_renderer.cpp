#include "render/character_renderer.hpp"

#include <cstddef>
#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <string>

#include "render/character_shaders.hpp"

namespace kiosk::render {
namespace {
const glm::mat4 kIdentity(1.0f);
}  // namespace

Status CharacterRenderer::init_pass(Pass& pass, const char* name, const char* fragment_source) {
  auto program = build_program(name, kCharacterVertexShader, fragment_source);
  if (!program) return program.error();
  pass.program.reset(*program);
  pass.u_wall_to_clip = glGetUniformLocation(*program, "u_wall_to_clip");
  pass.u_outline_m = glGetUniformLocation(*program, "u_outline_m");
  pass.u_model_pre = glGetUniformLocation(*program, "u_model_pre");
  const GLuint block = glGetUniformBlockIndex(*program, "Joints");
  if (block == GL_INVALID_INDEX) return make_error(std::string(name) + ": uniform block Joints not found");
  glUniformBlockBinding(*program, block, 0);
  return {};
}

void CharacterRenderer::set_vertex_layout() {
  const GLsizei stride = sizeof(MannequinVertex);
  auto at = [](std::size_t offset) { return reinterpret_cast<const void*>(offset); };
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, at(offsetof(MannequinVertex, position_model)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, at(offsetof(MannequinVertex, normal_model)));
  glEnableVertexAttribArray(2);
  glVertexAttribIPointer(2, 4, GL_UNSIGNED_BYTE, stride, at(offsetof(MannequinVertex, joints)));
  glEnableVertexAttribArray(3);
  glVertexAttribPointer(3, 4, GL_UNSIGNED_BYTE, GL_TRUE, stride, at(offsetof(MannequinVertex, weights)));
  glEnableVertexAttribArray(4);
  glVertexAttribPointer(4, 4, GL_UNSIGNED_BYTE, GL_TRUE, stride, at(offsetof(MannequinVertex, colour)));
}

Status CharacterRenderer::init(const MannequinMesh& mesh) {
  if (Status s = init_pass(fill_, "character", kCharacterFragmentShader); !s) return s;
  if (Status s = init_pass(outline_, "character outline", kOutlineFragmentShader); !s) return s;
  const GLuint p = fill_.program.id();
  u_outline_rgb_ = glGetUniformLocation(outline_.program.id(), "u_outline_rgb");
  u_rim_rgb_ = glGetUniformLocation(p, "u_rim_rgb");
  u_rim_strength_ = glGetUniformLocation(p, "u_rim_strength");
  u_shadow_level_ = glGetUniformLocation(p, "u_shadow_level");
  u_light_dir_ = glGetUniformLocation(p, "u_light_dir");

  glBindVertexArray(vao_.create());
  glBindBuffer(GL_ARRAY_BUFFER, vertices_.create());
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.vertices.size() * sizeof(MannequinVertex)),
               mesh.vertices.data(), GL_STATIC_DRAW);
  set_vertex_layout();
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices_.create());
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(std::uint32_t)),
               mesh.indices.data(), GL_STATIC_DRAW);
  glBindVertexArray(0);
  index_count_ = static_cast<GLsizei>(mesh.indices.size());
  mouth_ = mesh.mouth;
  body_index_count_ = mouth_.joint >= 0 ? static_cast<GLsizei>(mouth_.first_index) : index_count_;

  skin_.init(mesh.rest_positions_model, mesh.rest_rotations_model);
  return check_gl("character: mesh upload");
}

// skin(j) = T(position_world) R(rotation_world) R(bind_rotation)^-1 T(-bind_position): the
// bind pose is the mesh's pose (the rest pose unless the mesh was built in another).
void CharacterRenderer::upload_skin(const CharacterPose& pose) {
  skin_.upload(pose.joint_positions_world, pose.joint_rotations_world);
}

// The body, then the mouth with its opening applied before skinning.
void CharacterRenderer::draw_fill(const CharacterPose& pose, const glm::mat4& wall_to_clip,
                                  const CharacterStyle& style) {
  glUseProgram(fill_.program.id());
  glUniformMatrix4fv(fill_.u_wall_to_clip, 1, GL_FALSE, glm::value_ptr(wall_to_clip));
  glUniform1f(fill_.u_outline_m, 0.0f);
  glUniform3fv(u_rim_rgb_, 1, glm::value_ptr(style.rim_rgb));
  glUniform1f(u_rim_strength_, style.rim_strength);
  glUniform1f(u_shadow_level_, style.shadow_level);
  const glm::vec3 light = glm::normalize(style.light_dir_world);
  glUniform3fv(u_light_dir_, 1, glm::value_ptr(light));
  glCullFace(GL_BACK);
  glUniformMatrix4fv(fill_.u_model_pre, 1, GL_FALSE, glm::value_ptr(kIdentity));
  glDrawElements(GL_TRIANGLES, body_index_count_, GL_UNSIGNED_INT, nullptr);
  if (body_index_count_ == index_count_) return;
  const glm::mat4 mouth = mouth_matrix(mouth_, pose.mouth_open);
  glUniformMatrix4fv(fill_.u_model_pre, 1, GL_FALSE, glm::value_ptr(mouth));
  glDrawElements(GL_TRIANGLES, index_count_ - body_index_count_, GL_UNSIGNED_INT,
                 reinterpret_cast<const void*>(std::size_t{mouth_.first_index} * sizeof(std::uint32_t)));
}

Status CharacterRenderer::bind_pose(const CharacterPose& pose) {
  if (pose.joint_positions_world.size() != static_cast<std::size_t>(joint_count()) ||
      pose.joint_rotations_world.size() != static_cast<std::size_t>(joint_count()))
    return make_error("character: pose has " + std::to_string(pose.joint_positions_world.size()) +
                      " joints, the mannequin " + std::to_string(joint_count()));
  upload_skin(pose);
  return {};
}

Status CharacterRenderer::draw(const CharacterPose& pose, const glm::mat4& wall_to_clip, bool mirrored,
                               const CharacterStyle& style) {
  if (Status s = bind_pose(pose); !s) return s;
  glBindVertexArray(vao_.id());
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  glEnable(GL_CULL_FACE);
  glFrontFace(mirrored ? GL_CW : GL_CCW);
  // Fill first, so that the outline hull only shades the rim the body leaves uncovered.
  draw_fill(pose, wall_to_clip, style);
  if (style.outline_width_m > 0) {
    glUseProgram(outline_.program.id());
    glUniformMatrix4fv(outline_.u_wall_to_clip, 1, GL_FALSE, glm::value_ptr(wall_to_clip));
    glUniformMatrix4fv(outline_.u_model_pre, 1, GL_FALSE, glm::value_ptr(kIdentity));
    glUniform1f(outline_.u_outline_m, style.outline_width_m);
    glUniform3fv(u_outline_rgb_, 1, glm::value_ptr(style.outline_rgb));
    glCullFace(GL_FRONT);
    glDrawElements(GL_TRIANGLES, body_index_count_, GL_UNSIGNED_INT, nullptr);  // the mouth has none
  }
  glBindVertexArray(0);
  glDisable(GL_CULL_FACE);
  glDisable(GL_DEPTH_TEST);
  return check_gl("character: draw");
}

}  // namespace kiosk::render
