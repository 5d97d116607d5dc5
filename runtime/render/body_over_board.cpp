#include "render/body_over_board.hpp"

#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <string>

#include "render/character_shaders.hpp"

namespace kiosk::render {
namespace {

constexpr GLint kGhostDrawn = 1, kSolidDrawn = 2;  // stencil values (see the header)

// "Ghost": on the board and not moving with a solid joint. highp: the board's edge to the mm.
// Put between the #version / precision lines and each fragment shader's own part.
constexpr const char* kGhostTest = R"(#version 300 es
precision mediump float;
uniform highp vec4 u_board;
in highp vec2 v_wall;
in float v_solid;
bool ghost() {
  return v_solid < 0.5 && all(greaterThanEqual(v_wall, u_board.xy)) && all(lessThanEqual(v_wall, u_board.zw));
}
)";

constexpr const char* kFillShader = R"(
uniform vec3 u_rim_rgb;
uniform float u_rim_strength;
uniform float u_shadow_level;
uniform vec3 u_light_dir;
uniform int u_ghosts;
uniform float u_ghost_alpha;
in vec3 v_normal;
in vec3 v_colour;
out vec4 o_colour;
void main() {
  bool g = ghost();
  if (g != (u_ghosts == 1)) discard;
  vec3 n = normalize(v_normal);
  float wrap = dot(n, u_light_dir) * 0.5 + 0.5;
  float light = mix(u_shadow_level, 1.0, wrap * wrap);
  float facing = clamp(n.z, 0.0, 1.0);
  float away = 1.0 - facing;
  float rim = away * away * away * u_rim_strength;
  vec3 c = v_colour * light + u_rim_rgb * rim;
  o_colour = vec4(min(c, vec3(1.0)), g ? u_ghost_alpha : 1.0);
}
)";

// The hull: the usual dark outline for solid parts; for ghosts, the outline's colour and alpha.
constexpr const char* kHullShader = R"(
uniform vec3 u_outline_rgb;
uniform vec3 u_ghost_rgb;
uniform float u_ghost_alpha;
in vec3 v_normal;
in vec3 v_colour;
out vec4 o_colour;
void main() { o_colour = ghost() ? vec4(u_ghost_rgb, u_ghost_alpha) : vec4(u_outline_rgb, 1.0); }
)";

void set_stencil(GLenum func, GLint ref, GLenum on_pass) {
  glStencilFunc(func, ref, 0xFF);
  glStencilOp(GL_KEEP, GL_KEEP, on_pass);
}

void blend_over() {
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
}

}  // namespace

Result<BodyOverBoardMode> body_over_board_mode(std::string_view name) {
  for (auto m : {BodyOverBoardMode::kSolid, BodyOverBoardMode::kLight, BodyOverBoardMode::kOutline})
    if (name == body_over_board_name(m)) return m;
  return make_error("body over board: \"" + std::string(name) + "\" is not one of solid, light, outline");
}

std::string_view body_over_board_name(BodyOverBoardMode mode) {
  switch (mode) {
    case BodyOverBoardMode::kSolid:
      return "solid";
    case BodyOverBoardMode::kLight:
      return "light";
    case BodyOverBoardMode::kOutline:
      return "outline";
  }
  return "solid";
}

std::array<std::uint32_t, 4> solid_joint_mask(const Skeleton& skeleton, int elbow) {
  std::array<std::uint32_t, 4> mask{};
  if (elbow < 0) return mask;
  for (int j = 0; j < skeleton.joint_count() && j < 128; ++j) {
    for (int a = j; a >= 0; a = skeleton.parents[static_cast<std::size_t>(a)]) {
      if (a != elbow) continue;
      mask[static_cast<std::size_t>(j / 32)] |= 1u << (j % 32);
      break;
    }
  }
  return mask;
}

Status BodyOverBoard::init_program(Program& p, const char* name, const char* fragment_main) {
  const std::string fragment = std::string(kGhostTest) + fragment_main;
  auto program = build_program(name, kCharacterVertexShader, fragment.c_str());
  if (!program) return program.error();
  p.program.reset(*program);
  p.u_wall_to_clip = glGetUniformLocation(*program, "u_wall_to_clip");
  p.u_outline_m = glGetUniformLocation(*program, "u_outline_m");
  p.u_model_pre = glGetUniformLocation(*program, "u_model_pre");
  p.u_solid_joints = glGetUniformLocation(*program, "u_solid_joints");
  p.u_board = glGetUniformLocation(*program, "u_board");
  const GLuint block = glGetUniformBlockIndex(*program, "Joints");
  if (block == GL_INVALID_INDEX) return make_error(std::string(name) + ": uniform block Joints not found");
  glUniformBlockBinding(*program, block, 0);
  return {};
}

Status BodyOverBoard::init(const Skeleton& skeleton, const BodyOverBoardStyle& style) {
  if (style.pointing_elbow < -1 || style.pointing_elbow >= skeleton.joint_count())
    return make_error("body over board: pointing elbow " + std::to_string(style.pointing_elbow) +
                      " is not a joint of the skeleton (" + std::to_string(skeleton.joint_count()) + " joints)");
  if (!(style.light_alpha >= 0.0f && style.light_alpha <= 1.0f))
    return make_error("body over board: light_alpha " + std::to_string(style.light_alpha) + " is not in 0..1");
  style_ = style;
  solid_mask_ = solid_joint_mask(skeleton, style.pointing_elbow);
  if (Status s = init_program(fill_, "body over board fill", kFillShader); !s) return s;
  if (Status s = init_program(hull_, "body over board hull", kHullShader); !s) return s;
  const GLuint f = fill_.program.id(), h = hull_.program.id();
  u_ghosts_ = glGetUniformLocation(f, "u_ghosts");
  u_ghost_alpha_ = glGetUniformLocation(f, "u_ghost_alpha");
  u_rim_rgb_ = glGetUniformLocation(f, "u_rim_rgb");
  u_rim_strength_ = glGetUniformLocation(f, "u_rim_strength");
  u_shadow_level_ = glGetUniformLocation(f, "u_shadow_level");
  u_light_dir_ = glGetUniformLocation(f, "u_light_dir");
  u_outline_rgb_ = glGetUniformLocation(h, "u_outline_rgb");
  u_ghost_rgb_ = glGetUniformLocation(h, "u_ghost_rgb");
  u_hull_ghost_alpha_ = glGetUniformLocation(h, "u_ghost_alpha");
  return check_gl("body over board: programs");
}

void BodyOverBoard::use(const Program& p, const glm::mat4& wall_to_clip, float outline_m,
                        const BoardGeometry& board) const {
  glUseProgram(p.program.id());
  glUniformMatrix4fv(p.u_wall_to_clip, 1, GL_FALSE, glm::value_ptr(wall_to_clip));
  glUniform1f(p.u_outline_m, outline_m);
  glUniform4ui(p.u_solid_joints, solid_mask_[0], solid_mask_[1], solid_mask_[2], solid_mask_[3]);
  const auto lo = board.lower_left_wall_m;
  glUniform4f(p.u_board, static_cast<float>(lo.x()), static_cast<float>(lo.y()),
              static_cast<float>(lo.x() + board.width_m), static_cast<float>(lo.y() + board.height_m));
}

// Step 2 of the header's list; the fill program is in use, its u_ghosts set to 1.
void BodyOverBoard::draw_ghosts(CharacterRenderer& character, const CharacterPose& pose) {
  if (style_.mode == BodyOverBoardMode::kSolid) {
    glUniform1f(u_ghost_alpha_, 1.0f);
    set_stencil(GL_ALWAYS, kGhostDrawn, GL_REPLACE);
    character.draw_mesh(pose, fill_.u_model_pre, true);
    return;
  }
  // The nearest ghost surface's depth, where no solid part was drawn.
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  set_stencil(GL_NOTEQUAL, kSolidDrawn, GL_KEEP);
  character.draw_mesh(pose, fill_.u_model_pre, true);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  if (style_.mode != BodyOverBoardMode::kLight) return;
  // That surface only, blended once per pixel.
  glUniform1f(u_ghost_alpha_, style_.light_alpha);
  blend_over();
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_FALSE);
  set_stencil(GL_EQUAL, 0, GL_INCR);
  character.draw_mesh(pose, fill_.u_model_pre, true);
  glDepthMask(GL_TRUE);
  glDepthFunc(GL_LESS);
  glDisable(GL_BLEND);
}

void BodyOverBoard::draw_hull(CharacterRenderer& character, const CharacterPose& pose, const glm::mat4& wall_to_clip,
                              const CharacterStyle& style, const BoardGeometry& board) {
  use(hull_, wall_to_clip, style.outline_width_m, board);
  glUniform3fv(u_outline_rgb_, 1, glm::value_ptr(style.outline_rgb));
  const bool outline = style_.mode == BodyOverBoardMode::kOutline;
  glUniform3fv(u_ghost_rgb_, 1, glm::value_ptr(outline ? style_.outline_rgb : style.outline_rgb));
  glUniform1f(u_hull_ghost_alpha_, style_.mode == BodyOverBoardMode::kLight ? style_.light_alpha : 1.0f);
  if (style_.mode == BodyOverBoardMode::kSolid) {
    set_stencil(GL_ALWAYS, 0, GL_KEEP);
  } else {
    set_stencil(GL_EQUAL, 0, GL_INCR);
    if (style_.mode == BodyOverBoardMode::kLight) blend_over();
  }
  glCullFace(GL_FRONT);
  character.draw_mesh(pose, hull_.u_model_pre, false);  // the mouth has no outline
  glDisable(GL_BLEND);
}

Status BodyOverBoard::draw(CharacterRenderer& character, const CharacterPose& pose, const glm::mat4& wall_to_clip,
                           bool mirrored, const CharacterStyle& style, const BoardGeometry& board) {
  if (Status s = character.bind_pose(pose); !s) return s;
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  glEnable(GL_CULL_FACE);
  glFrontFace(mirrored ? GL_CW : GL_CCW);
  glCullFace(GL_BACK);
  glEnable(GL_STENCIL_TEST);
  glStencilMask(0xFF);

  use(fill_, wall_to_clip, 0.0f, board);
  glUniform3fv(u_rim_rgb_, 1, glm::value_ptr(style.rim_rgb));
  glUniform1f(u_rim_strength_, style.rim_strength);
  glUniform1f(u_shadow_level_, style.shadow_level);
  const glm::vec3 light = glm::normalize(style.light_dir_world);
  glUniform3fv(u_light_dir_, 1, glm::value_ptr(light));
  glUniform1i(u_ghosts_, 0);
  set_stencil(GL_ALWAYS, kSolidDrawn, GL_REPLACE);
  character.draw_mesh(pose, fill_.u_model_pre, true);
  glUniform1i(u_ghosts_, 1);
  draw_ghosts(character, pose);
  if (style.outline_width_m > 0) draw_hull(character, pose, wall_to_clip, style, board);

  glBindVertexArray(0);
  glDisable(GL_STENCIL_TEST);
  glDisable(GL_CULL_FACE);
  glDisable(GL_DEPTH_TEST);
  return check_gl("body over board: draw");
}

void BodyOverBoard::begin_over_body() {
  glEnable(GL_STENCIL_TEST);
  set_stencil(GL_EQUAL, kGhostDrawn, GL_KEEP);
}

void BodyOverBoard::end_over_body() { glDisable(GL_STENCIL_TEST); }

}  // namespace kiosk::render
