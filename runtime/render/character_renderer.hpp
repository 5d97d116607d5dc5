// Draws the skinned mannequin so that it reads as projected light on a printed map: a solid
// fill per body part, soft (half-Lambert) shading from a key light above-left, a rim light
// along the silhouette and a dark outline (an inverted hull: back faces pushed out along their
// normals), all in world metres through the wall -> projector matrix. The mouth (the mesh's
// last triangles) is drawn after the body with its height scaled by CharacterPose::mouth_open.
#pragma once

#include <GLES3/gl3.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <span>

#include "core/result.hpp"
#include "render/gl_util.hpp"
#include "render/gpu_types.hpp"
#include "render/skin_palette.hpp"
#include "render/mannequin_mesh.hpp"

namespace kiosk::render {

// A pose in world space: each joint's position (metres) and rotation, after forward
// kinematics and the placement of the figure in front of the wall.
struct CharacterPose {
  std::span<const Eigen::Vector3f> joint_positions_world;
  std::span<const Eigen::Quaternionf> joint_rotations_world;
  float mouth_open = 0.0f;  // 0 closed .. 1 wide open (runtime/voice: mouth_openness)
  // Where the eyes look (a compiled character's eye bones; null: with the head). The mannequin
  // has no eye bones and ignores it.
  const Eigen::Vector3f* gaze_target_world = nullptr;
};

struct CharacterStyle {
  float outline_width_m = 0.009f;  // 0 draws no outline
  glm::vec3 outline_rgb{0.06f, 0.08f, 0.16f};
  glm::vec3 rim_rgb{1.0f, 0.97f, 0.85f};
  float rim_strength = 0.55f;
  float shadow_level = 0.45f;  // brightness of the side facing away from the light
  glm::vec3 light_dir_world{-0.45f, 0.65f, 0.62f};
};

class CharacterRenderer {
 public:
  // Uploads the mesh and builds the program; needs a current GLES 3.0 context.
  Status init(const MannequinMesh& mesh);

  // Draws with depth test into the bound framebuffer. `pose` must have one transform per joint
  // of the skeleton the mesh was built from. No allocation.
  Status draw(const CharacterPose& pose, const glm::mat4& wall_to_clip, bool mirrored, const CharacterStyle& style);

  int joint_count() const { return skin_.joint_count(); }

  // For other passes over the same mesh (body_over_board, with a vertex array of its own over
  // vertex_buffer(), laid out by set_vertex_layout): checks the pose and uploads its skinning
  // to the Joints block's binding 0.
  Status bind_pose(const CharacterPose& pose);
  GLuint vertex_buffer() const { return vertices_.id(); }
  // The MannequinVertex attributes (locations 0-4) of the bound GL_ARRAY_BUFFER, into the
  // bound vertex array.
  static void set_vertex_layout();

 private:
  void upload_skin(const CharacterPose& pose);

  struct Pass {
    GlProgram program;
    GLint u_wall_to_clip = -1, u_outline_m = -1, u_model_pre = -1;
  };
  void draw_fill(const CharacterPose& pose, const glm::mat4& wall_to_clip, const CharacterStyle& style);
  Status init_pass(Pass& pass, const char* name, const char* fragment_source);

  Pass fill_, outline_;
  GlVertexArray vao_;
  GlBuffer vertices_, indices_;
  GLsizei index_count_ = 0;
  GLsizei body_index_count_ = 0;  // everything but the mouth, which ends the index buffer
  MannequinMouth mouth_;
  GLint u_outline_rgb_ = -1;
  GLint u_rim_rgb_ = -1, u_rim_strength_ = -1, u_shadow_level_ = -1, u_light_dir_ = -1;
  SkinPalette skin_;  // the Joints block
};

}  // namespace kiosk::render
