// Draws a compiled character (runtime/character's CharacterView) the way the mannequin is drawn
// (character_renderer.hpp: soft half-Lambert light, rim light, inverted-hull outline, in world
// metres through the wall -> projector matrix), with GPU linear-blend skinning from the same
// Joints uniform block, its base colour textures (RGBA8, uploaded at init; a white 1x1 one for
// submeshes without), and the mouth and blink morph targets in the vertex shader.
// Per frame: one palette upload and two draws per submesh (fill, outline); no allocation.
#pragma once

#include <GLES3/gl3.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <span>
#include <vector>

#include "character/character_view.hpp"
#include "core/result.hpp"
#include "render/character_renderer.hpp"
#include "render/gl_util.hpp"
#include "render/gpu_types.hpp"

namespace kiosk::render {

// The character's pose in world space (runtime/character's Retargeter output).
struct SkinnedPose {
  std::span<const Eigen::Vector3f> joint_positions_world;
  std::span<const Eigen::Quaternionf> joint_rotations_world;
  float mouth_open = 0;  // 0..1: the "aa" morph's weight
  float blink = 0;       // 0..1: the "blink" morph's weight
};

class SkinnedCharacterRenderer {
 public:
  // Uploads the mesh, morphs and textures; needs a current GLES 3.0 context. The view's bytes
  // need not outlive init().
  Status init(const character::CharacterView& character);
  Status draw(const SkinnedPose& pose, const glm::mat4& wall_to_clip, bool mirrored, const CharacterStyle& style);

  int joint_count() const { return skin_.joint_count(); }
  int triangle_count() const { return triangle_count_; }

 private:
  struct Pass {
    GlProgram program;
    GLint u_wall_to_clip = -1, u_outline_m = -1, u_morph_weights = -1;
  };
  struct Part {
    GLsizei first_index = 0, index_count = 0;
    int texture = -1;  // into textures_, -1: the white one
  };
  Status init_pass(Pass& pass, const char* name, const char* fragment_source);
  Status upload_mesh(const character::CharacterView& character);
  void upload_textures(const character::CharacterView& character);
  void upload_skin(const SkinnedPose& pose);
  void draw_parts(bool textured);

  Pass fill_, outline_;
  GlVertexArray vao_;
  GlBuffer vertices_, morphs_, indices_;
  std::unique_ptr<GlTexture[]> textures_;  // GL objects do not move: sized once at init
  GlTexture white_;
  std::vector<Part> parts_;
  int triangle_count_ = 0;
  GLint u_texture_ = -1, u_outline_rgb_ = -1;
  GLint u_rim_rgb_ = -1, u_rim_strength_ = -1, u_shadow_level_ = -1, u_light_dir_ = -1;
  SkinPalette skin_;  // the Joints block
};

}  // namespace kiosk::render
