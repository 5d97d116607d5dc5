#include "render/skinned_character_renderer.hpp"

#include <cstddef>
#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <string>

#include "render/character_shaders.hpp"
#include "render/skinned_character_shaders.hpp"

namespace kiosk::render {
namespace {

// Per vertex, the two morph targets' deltas (dense: the shader reads one attribute each).
struct MorphVertex {
  float mouth[3];
  float blink[3];
};

void scatter(const character::CharacterView& c, std::int32_t morph, int slot, std::vector<MorphVertex>& out) {
  if (morph < 0) return;
  for (const auto& d : c.deltas(c.morphs()[static_cast<std::size_t>(morph)]))
    for (int k = 0; k < 3; ++k) (slot == 0 ? out[d.vertex].mouth : out[d.vertex].blink)[k] = d.delta_position_m[k];
}

Eigen::Quaternionf quat(const float (&q)[4]) { return Eigen::Quaternionf(q[3], q[0], q[1], q[2]); }

}  // namespace

Status SkinnedCharacterRenderer::init_pass(Pass& pass, const char* name, const char* fragment_source) {
  auto program = build_program(name, kSkinnedVertexShader, fragment_source);
  if (!program) return program.error();
  pass.program.reset(*program);
  pass.u_wall_to_clip = glGetUniformLocation(*program, "u_wall_to_clip");
  pass.u_outline_m = glGetUniformLocation(*program, "u_outline_m");
  pass.u_morph_weights = glGetUniformLocation(*program, "u_morph_weights");
  const GLuint block = glGetUniformBlockIndex(*program, "Joints");
  if (block == GL_INVALID_INDEX) return make_error(std::string(name) + ": uniform block Joints not found");
  glUniformBlockBinding(*program, block, 0);
  return {};
}

Status SkinnedCharacterRenderer::upload_mesh(const character::CharacterView& c) {
  using character::CharacterVertex;
  glBindVertexArray(vao_.create());
  glBindBuffer(GL_ARRAY_BUFFER, vertices_.create());
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(c.vertices().size_bytes()), c.vertices().data(),
               GL_STATIC_DRAW);
  const GLsizei stride = sizeof(CharacterVertex);
  auto at = [](std::size_t offset) { return reinterpret_cast<const void*>(offset); };
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, at(offsetof(CharacterVertex, position_model)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, at(offsetof(CharacterVertex, normal_model)));
  glEnableVertexAttribArray(2);
  glVertexAttribIPointer(2, 4, GL_UNSIGNED_BYTE, stride, at(offsetof(CharacterVertex, joints)));
  glEnableVertexAttribArray(3);
  glVertexAttribPointer(3, 4, GL_UNSIGNED_BYTE, GL_TRUE, stride, at(offsetof(CharacterVertex, weights)));
  glEnableVertexAttribArray(4);
  glVertexAttribPointer(4, 4, GL_UNSIGNED_BYTE, GL_TRUE, stride, at(offsetof(CharacterVertex, colour)));
  glEnableVertexAttribArray(5);
  glVertexAttribPointer(5, 2, GL_FLOAT, GL_FALSE, stride, at(offsetof(CharacterVertex, uv)));

  std::vector<MorphVertex> morph(c.vertices().size(), MorphVertex{});
  scatter(c, c.header().mouth_morph, 0, morph);
  scatter(c, c.header().blink_morph, 1, morph);
  glBindBuffer(GL_ARRAY_BUFFER, morphs_.create());
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(morph.size() * sizeof(MorphVertex)), morph.data(),
               GL_STATIC_DRAW);
  glEnableVertexAttribArray(6);
  glVertexAttribPointer(6, 3, GL_FLOAT, GL_FALSE, sizeof(MorphVertex), at(offsetof(MorphVertex, mouth)));
  glEnableVertexAttribArray(7);
  glVertexAttribPointer(7, 3, GL_FLOAT, GL_FALSE, sizeof(MorphVertex), at(offsetof(MorphVertex, blink)));

  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices_.create());
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(c.indices().size_bytes()), c.indices().data(),
               GL_STATIC_DRAW);
  glBindVertexArray(0);
  for (const auto& s : c.submeshes())
    parts_.push_back({static_cast<GLsizei>(s.first_index), static_cast<GLsizei>(s.index_count), s.texture});
  triangle_count_ = static_cast<int>(c.indices().size() / 3);
  return check_gl("skinned character: mesh upload");
}

void SkinnedCharacterRenderer::upload_textures(const character::CharacterView& c) {
  auto upload = [](GlTexture& t, int w, int h, const void* rgba) {
    glBindTexture(GL_TEXTURE_2D, t.create());
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    // No mip levels: glGenerateMipmap compiles a blit shader per context on Mesa (README).
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  };
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  const std::uint8_t white[4] = {255, 255, 255, 255};
  upload(white_, 1, 1, white);
  textures_ = std::make_unique<GlTexture[]>(c.textures().size());
  for (std::size_t t = 0; t < c.textures().size(); ++t) {
    const auto& rec = c.textures()[t];
    upload(textures_[t], static_cast<int>(rec.width), static_cast<int>(rec.height), c.pixels(rec).data());
  }
  glBindTexture(GL_TEXTURE_2D, 0);
}

Status SkinnedCharacterRenderer::init(const character::CharacterView& c) {
  if (c.joints().size() > static_cast<std::size_t>(kMaxSkinJoints))
    return make_error(c.name() + ": " + std::to_string(c.joints().size()) + " joints, the palette holds " +
                      std::to_string(kMaxSkinJoints));
  if (Status s = init_pass(fill_, "skinned character", kSkinnedFragmentShader); !s) return s;
  if (Status s = init_pass(outline_, "skinned character outline", kOutlineFragmentShader); !s) return s;
  const GLuint p = fill_.program.id();
  u_texture_ = glGetUniformLocation(p, "u_texture");
  u_outline_rgb_ = glGetUniformLocation(outline_.program.id(), "u_outline_rgb");
  u_rim_rgb_ = glGetUniformLocation(p, "u_rim_rgb");
  u_rim_strength_ = glGetUniformLocation(p, "u_rim_strength");
  u_shadow_level_ = glGetUniformLocation(p, "u_shadow_level");
  u_light_dir_ = glGetUniformLocation(p, "u_light_dir");
  if (Status s = upload_mesh(c); !s) return s;
  upload_textures(c);
  std::vector<Eigen::Vector3f> bind_positions;
  std::vector<Eigen::Quaternionf> bind_rotations;
  for (const auto& j : c.joints()) {
    bind_positions.emplace_back(j.bind_position_model_m[0], j.bind_position_model_m[1], j.bind_position_model_m[2]);
    bind_rotations.push_back(quat(j.bind_rotation_model));
  }
  skin_.init(std::move(bind_positions), bind_rotations);
  return check_gl("skinned character: init");
}

// skin(j) = T(position_world) R(rotation_world) R(bind_rotation)^-1 T(-bind_position).
void SkinnedCharacterRenderer::upload_skin(const SkinnedPose& pose) {
  skin_.upload(pose.joint_positions_world, pose.joint_rotations_world);
}

void SkinnedCharacterRenderer::draw_parts(bool textured) {
  for (const Part& part : parts_) {
    if (textured) {
      const GlTexture& t = part.texture >= 0 ? textures_[static_cast<std::size_t>(part.texture)] : white_;
      glBindTexture(GL_TEXTURE_2D, t.id());
    }
    glDrawElements(GL_TRIANGLES, part.index_count, GL_UNSIGNED_INT,
                   reinterpret_cast<const void*>(static_cast<std::size_t>(part.first_index) * sizeof(std::uint32_t)));
  }
}

Status SkinnedCharacterRenderer::draw(const SkinnedPose& pose, const glm::mat4& wall_to_clip, bool mirrored,
                                      const CharacterStyle& style) {
  if (pose.joint_positions_world.size() != static_cast<std::size_t>(joint_count()) ||
      pose.joint_rotations_world.size() != static_cast<std::size_t>(joint_count()))
    return make_error("skinned character: pose has " + std::to_string(pose.joint_positions_world.size()) +
                      " joints, the character " + std::to_string(joint_count()));
  upload_skin(pose);
  glBindVertexArray(vao_.id());
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  glEnable(GL_CULL_FACE);
  glFrontFace(mirrored ? GL_CW : GL_CCW);
  const glm::vec2 morph(pose.mouth_open, pose.blink);

  glUseProgram(fill_.program.id());
  glUniformMatrix4fv(fill_.u_wall_to_clip, 1, GL_FALSE, glm::value_ptr(wall_to_clip));
  glUniform1f(fill_.u_outline_m, 0.0f);
  glUniform2fv(fill_.u_morph_weights, 1, glm::value_ptr(morph));
  glUniform1i(u_texture_, 0);
  glUniform3fv(u_rim_rgb_, 1, glm::value_ptr(style.rim_rgb));
  glUniform1f(u_rim_strength_, style.rim_strength);
  glUniform1f(u_shadow_level_, style.shadow_level);
  const glm::vec3 light = glm::normalize(style.light_dir_world);
  glUniform3fv(u_light_dir_, 1, glm::value_ptr(light));
  glActiveTexture(GL_TEXTURE0);
  glCullFace(GL_BACK);
  draw_parts(true);
  if (style.outline_width_m > 0) {
    glUseProgram(outline_.program.id());
    glUniformMatrix4fv(outline_.u_wall_to_clip, 1, GL_FALSE, glm::value_ptr(wall_to_clip));
    glUniform1f(outline_.u_outline_m, style.outline_width_m);
    glUniform2fv(outline_.u_morph_weights, 1, glm::value_ptr(morph));
    glUniform3fv(u_outline_rgb_, 1, glm::value_ptr(style.outline_rgb));
    glCullFace(GL_FRONT);
    draw_parts(false);
  }
  glBindTexture(GL_TEXTURE_2D, 0);
  glBindVertexArray(0);
  glDisable(GL_CULL_FACE);
  glDisable(GL_DEPTH_TEST);
  return check_gl("skinned character: draw");
}

}  // namespace kiosk::render
