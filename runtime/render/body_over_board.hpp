// The body where it stands in front of the printed map (issue 22): the parts of the guide whose
// wall projection falls on the board drawn as they are ("solid", today's look), lighter ("light":
// blended over what is under them) or as a silhouette ("outline": the board shows through, a
// bright line around it), the pointing arm from the elbow out and the hand always solid; and the
// route layer drawn again over the body where they overlap ("route_over_body").
//
// How: the mesh's vertices and skinning (CharacterRenderer's buffer and bind_pose) with an index
// buffer of its own, cut once at init into the arm's triangles (S: the elbow's subtree, by skin
// weight) and the rest (R, then the mouth), drawn through two programs of this file whose
// fragments on the board (the wall position, character_shaders.hpp's v_wall) take the ghost look.
// The stencil records per pixel what ended up nearest: 0 nothing (or the outline's see-through
// inside), 1 the rest of the body, 2 the arm over the board.
//   solid:   R (stencil 1), S (2), the hull: today's passes, one mesh's worth;
//   light:   S over the board (2), S beside it, R's nearest depth where not 2, R blended once per
//            pixel (LEQUAL; over the board at light_alpha), the hull (ghost part blended);
//   outline: S as in light, R with alpha 0 over the board (depth only there), the hull once per
//            pixel where nothing was drawn, R's at outline_width_m, over the board in outline_rgb.
// So a solid hand behind a lighter torso shows whole, beside the board the nearest part wins as
// today, and the route redrawn with stencil == 1 lands on the body but never on the pointing arm
// over the board.
#pragma once

#include <GLES3/gl3.h>

#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

#include "core/result.hpp"
#include "render/character_renderer.hpp"
#include "render/gl_util.hpp"
#include "render/gpu_types.hpp"
#include "render/mannequin_mesh.hpp"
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
  // "outline": the silhouette's colour over the board and its width (the rest of the body's
  // outline beside the board takes that width too). A projector draws with light: a dark line
  // would be no line on the printed map; the shirt's blue, brighter, reads on it.
  glm::vec3 outline_rgb{0.30f, 0.62f, 1.0f};
  float outline_width_m = 0.016f;

  // Today's look, drawn by CharacterRenderer alone (no stencil, no extra pass).
  bool plain() const { return mode == BodyOverBoardMode::kSolid && !route_over_body; }
  // Whether the route layer is drawn again over the body (not in "outline": it shows through).
  bool route_pass() const { return route_over_body && mode != BodyOverBoardMode::kOutline; }
};

// Per joint: true for `elbow` and every joint below it; all false for elbow -1.
std::vector<bool> solid_joints(const Skeleton& skeleton, int elbow);

// The mesh's body triangles (the mouth excluded) cut into those that move with the solid joints
// (the mean of their vertices' solid weight at least 1/2) and the rest, each in mesh order.
struct SplitIndices {
  std::vector<std::uint32_t> solid, rest;
};
SplitIndices split_body_triangles(const MannequinMesh& mesh, const std::vector<bool>& solid);

class BodyOverBoard {
 public:
  // Builds the programs and the index buffer over `character`'s vertices (`mesh` is what it was
  // initialised with); needs a current GLES 3.0 context. Refuses an elbow not in the skeleton,
  // a light_alpha outside 0..1 and a negative outline_width_m.
  Status init(const Skeleton& skeleton, const MannequinMesh& mesh, const CharacterRenderer& character,
              const BodyOverBoardStyle& style);

  // Draws the character into the bound framebuffer, whose stencil must be cleared to 0. No
  // allocation.
  Status draw(CharacterRenderer& character, const CharacterPose& pose, const glm::mat4& wall_to_clip, bool mirrored,
              const CharacterStyle& style, const BoardGeometry& board);

  // Around what should land only on the body but not on the arm over the board (the route
  // layer drawn again).
  static void begin_over_body();
  static void end_over_body();

  const BodyOverBoardStyle& style() const { return style_; }
  std::size_t solid_triangles() const { return solid_count_ / 3; }

 private:
  struct Program {
    GlProgram program;
    GLint u_wall_to_clip = -1, u_outline_m = -1, u_model_pre = -1, u_board = -1;
    GLint u_region = -1, u_ghost_alpha = -1;
  };
  enum Region : GLint { kEverywhere = 0, kOnBoard = 1, kBesideBoard = 2 };
  struct Range {
    GLsizei first = 0, count = 0;
  };
  Status init_program(Program& p, const char* name, const char* fragment_main);
  void use(const Program& p, const glm::mat4& wall_to_clip, float outline_m, const BoardGeometry& board) const;
  void draw_range(const Program& p, Range r, Region region, float ghost_alpha) const;
  // The rest of the body, then the mouth opened by `pose`.
  void draw_rest(const Program& p, const CharacterPose& pose, float ghost_alpha) const;
  void draw_arm_first();
  void draw_rest_passes(const CharacterPose& pose);
  void draw_hull(const glm::mat4& wall_to_clip, const CharacterStyle& style, const BoardGeometry& board);

  BodyOverBoardStyle style_;
  Program fill_, hull_;
  GLint u_rim_rgb_ = -1, u_rim_strength_ = -1, u_shadow_level_ = -1, u_light_dir_ = -1;
  GLint u_outline_rgb_ = -1, u_ghost_rgb_ = -1;
  GlVertexArray vao_;
  GlBuffer indices_;
  Range solid_, rest_, mouth_;
  GLsizei solid_count_ = 0;
  MannequinMouth mouth_shape_;
};

}  // namespace kiosk::render
