// The body where it stands in front of the printed map (issue 22): the parts of the guide whose
// wall projection falls on the board drawn as they are ("solid", today's look), lighter ("light":
// blended over what is under them) or as a silhouette ("outline": the board shows through, a
// bright line around it), the pointing arm from the elbow out and the hand always solid; and the
// route layer drawn again over the body where they overlap ("route_over_body").
//
// How: the same mesh and skinning as CharacterRenderer (its bind_pose / draw_mesh), through two
// programs of this file's own whose fragments tell "ghost" (on the board, not solid) from solid
// by the point's wall position and the solid joints' weight (character_shaders.hpp hands both
// on). The stencil buffer records per pixel what ended up nearest:
//   0 nothing (or the outline's see-through inside), 1 ghost body drawn, 2 solid body.
//   1. solid fragments, depth-tested, stencil 2;
//   2. solid: ghost fragments opaque, stencil 1 where nearest;
//      light: ghost depth only where not solid, then blended once per pixel (LEQUAL), stencil 1;
//      outline: ghost depth only where not solid (the hull then shows only around the outside);
//   3. the outline hull: dark for solid parts, blended (light) or bright (outline) for ghosts,
//      once per pixel outside the body in light and outline.
// So a solid hand behind a lighter torso shows whole, and the route redrawn with stencil == 1
// lands on the ghost body only, never on the pointing hand.
#pragma once

#include <GLES3/gl3.h>

#include <array>
#include <cstdint>
#include <string_view>

#include "core/result.hpp"
#include "render/character_renderer.hpp"
#include "render/gl_util.hpp"
#include "render/gpu_types.hpp"
#include "render/projection.hpp"
#include "skeleton/skeleton.hpp"

namespace kiosk::render {

enum class BodyOverBoardMode : std::uint8_t { kSolid, kLight, kOutline };

// "solid", "light", "outline" (the board.toml values); anything else is an error naming it.
Result<BodyOverBoardMode> body_over_board_mode(std::string_view name);
std::string_view body_over_board_name(BodyOverBoardMode mode);

struct BodyOverBoardStyle {
  BodyOverBoardMode mode = BodyOverBoardMode::kSolid;
  bool route_over_body = false;  // the route layer again over the (non-solid) body on the board
  // The pointing arm's elbow: its bone (the forearm) and every bone below it (hand, fingers)
  // stay solid. -1: none (the whole body over the board follows `mode`).
  int pointing_elbow = -1;
  float light_alpha = 0.35f;  // "light": the body's opacity over the board
  // "outline": the silhouette's colour over the board. A projector draws with light: a dark
  // line would be no line on the printed map.
  glm::vec3 outline_rgb{0.92f, 0.96f, 1.0f};

  // Today's look, drawn by CharacterRenderer alone (no stencil, no extra pass).
  bool plain() const { return mode == BodyOverBoardMode::kSolid && !route_over_body; }
  // Whether the route layer is drawn again over the body (not in "outline": it shows through).
  bool route_pass() const { return route_over_body && mode != BodyOverBoardMode::kOutline; }
};

// Bit j (word j / 32) set for `elbow` and every joint below it; all clear for elbow -1.
std::array<std::uint32_t, 4> solid_joint_mask(const Skeleton& skeleton, int elbow);

class BodyOverBoard {
 public:
  // Builds the programs; needs a current GLES 3.0 context. Refuses an elbow not in the
  // skeleton and a light_alpha outside 0..1.
  Status init(const Skeleton& skeleton, const BodyOverBoardStyle& style);

  // Draws the character into the bound framebuffer, whose stencil must be cleared to 0. No
  // allocation.
  Status draw(CharacterRenderer& character, const CharacterPose& pose, const glm::mat4& wall_to_clip, bool mirrored,
              const CharacterStyle& style, const BoardGeometry& board);

  // Around what should land only on the ghost body (the route layer drawn again).
  static void begin_over_body();
  static void end_over_body();

  const BodyOverBoardStyle& style() const { return style_; }

 private:
  struct Program {
    GlProgram program;
    GLint u_wall_to_clip = -1, u_outline_m = -1, u_model_pre = -1, u_solid_joints = -1, u_board = -1;
  };
  Status init_program(Program& p, const char* name, const char* fragment_main);
  void use(const Program& p, const glm::mat4& wall_to_clip, float outline_m, const BoardGeometry& board) const;
  void draw_ghosts(CharacterRenderer& character, const CharacterPose& pose);
  void draw_hull(CharacterRenderer& character, const CharacterPose& pose, const glm::mat4& wall_to_clip,
                 const CharacterStyle& style, const BoardGeometry& board);

  BodyOverBoardStyle style_;
  std::array<std::uint32_t, 4> solid_mask_{};
  Program fill_, hull_;
  GLint u_ghosts_ = -1, u_ghost_alpha_ = -1;
  GLint u_rim_rgb_ = -1, u_rim_strength_ = -1, u_shadow_level_ = -1, u_light_dir_ = -1;
  GLint u_outline_rgb_ = -1, u_ghost_rgb_ = -1, u_hull_ghost_alpha_ = -1;
};

}  // namespace kiosk::render
