#include "render/body_over_board.hpp"

#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <string>

#include "render/character_shaders.hpp"

namespace kiosk::render {
namespace {

const glm::mat4 kIdentity(1.0f);
constexpr GLint kRestDrawn = 1, kArmOnBoard = 2;  // stencil values (see the header)

// On the board: the fragment's point on the wall (highp: the board's edge to the mm). Put in
// front of each fragment shader's own part.
constexpr const char* kOnBoardTest = R"(#version 300 es
precision mediump float;
uniform highp vec4 u_board;
uniform int u_region;
uniform float u_ghost_alpha;
in highp vec2 v_wall;
bool on_board() { return all(greaterThanEqual(v_wall, u_board.xy)) && all(lessThanEqual(v_wall, u_board.zw)); }
)";

// The fill: kCharacterFragmentShader's shading (keep the two alike), over the board at
// u_ghost_alpha; u_region 1 keeps only the fragments on the board, 2 only those beside it.
constexpr const char* kFillShader = R"(
uniform vec3 u_rim_rgb;
uniform float u_rim_strength;
uniform float u_shadow_level;
uniform vec3 u_light_dir;
in vec3 v_normal;
in vec3 v_colour;
out vec4 o_colour;
void main() {
  bool on = on_board();
  if ((u_region == 1 && !on) || (u_region == 2 && on)) discard;
  vec3 n = normalize(v_normal);
  float wrap = dot(n, u_light_dir) * 0.5 + 0.5;
  float light = mix(u_shadow_level, 1.0, wrap * wrap);
  float facing = clamp(n.z, 0.0, 1.0);
  float away = 1.0 - facing;
  float rim = away * away * away * u_rim_strength;
  vec3 c = v_colour * light + u_rim_rgb * rim;
  o_colour = vec4(min(c, vec3(1.0)), on ? u_ghost_alpha : 1.0);
}
)";

// The hull: the usual dark outline beside the board; over it u_ghost_rgb at u_ghost_alpha;
// u_region as the fill's.
constexpr const char* kHullShader = R"(
uniform vec3 u_outline_rgb;
uniform vec3 u_ghost_rgb;
in vec3 v_normal;
in vec3 v_colour;
out vec4 o_colour;
void main() {
  bool on = on_board();
  if ((u_region == 1 && !on) || (u_region == 2 && on)) discard;
  o_colour = on ? vec4(u_ghost_rgb, u_ghost_alpha) : vec4(u_outline_rgb, 1.0);
}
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

std::vector<bool> solid_joints(const Skeleton& skeleton, int elbow) {
  std::vector<bool> solid(static_cast<std::size_t>(skeleton.joint_count()), false);
  if (elbow < 0 || elbow >= skeleton.joint_count()) return solid;
  // Parents precede their children: one pass down the list.
  for (int j = elbow; j < skeleton.joint_count(); ++j) {
    const int parent = skeleton.parents[static_cast<std::size_t>(j)];
    solid[static_cast<std::size_t>(j)] = j == elbow || (parent >= 0 && solid[static_cast<std::size_t>(parent)]);
  }
  return solid;
}

SplitIndices split_body_triangles(const MannequinMesh& mesh, const std::vector<bool>& solid) {
  auto solid_weight = [&](std::uint32_t v) {
    const MannequinVertex& x = mesh.vertices[v];
    float w = 0;
    for (int k = 0; k < 4; ++k)
      if (x.joints[k] < solid.size() && solid[x.joints[k]]) w += x.weights[k] / 255.0f;
    return w;
  };
  const std::size_t body = mesh.mouth.joint >= 0 ? mesh.mouth.first_index : mesh.indices.size();
  SplitIndices out;
  for (std::size_t i = 0; i + 2 < body; i += 3) {
    const std::uint32_t* t = &mesh.indices[i];
    auto& to = solid_weight(t[0]) + solid_weight(t[1]) + solid_weight(t[2]) >= 1.5f ? out.solid : out.rest;
    to.insert(to.end(), t, t + 3);
  }
  return out;
}

Status BodyOverBoard::init_program(Program& p, const char* name, const char* fragment_main) {
  const std::string fragment = std::string(kOnBoardTest) + fragment_main;
  auto program = build_program(name, kCharacterVertexShader, fragment.c_str());
  if (!program) return program.error();
  p.program.reset(*program);
  p.u_wall_to_clip = glGetUniformLocation(*program, "u_wall_to_clip");
  p.u_outline_m = glGetUniformLocation(*program, "u_outline_m");
  p.u_model_pre = glGetUniformLocation(*program, "u_model_pre");
  p.u_board = glGetUniformLocation(*program, "u_board");
  p.u_region = glGetUniformLocation(*program, "u_region");
  p.u_ghost_alpha = glGetUniformLocation(*program, "u_ghost_alpha");
  const GLuint block = glGetUniformBlockIndex(*program, "Joints");
  if (block == GL_INVALID_INDEX) return make_error(std::string(name) + ": uniform block Joints not found");
  glUniformBlockBinding(*program, block, 0);
  return {};
}

Status BodyOverBoard::init(const Skeleton& skeleton, const MannequinMesh& mesh, const CharacterRenderer& character,
                           const BodyOverBoardStyle& style) {
  if (style.pointing_elbow < -1 || style.pointing_elbow >= skeleton.joint_count())
    return make_error("body over board: pointing elbow " + std::to_string(style.pointing_elbow) +
                      " is not a joint of the skeleton (" + std::to_string(skeleton.joint_count()) + " joints)");
  if (!(style.light_alpha >= 0.0f && style.light_alpha <= 1.0f))
    return make_error("body over board: light_alpha " + std::to_string(style.light_alpha) + " is not in 0..1");
  if (!(style.outline_width_m >= 0.0f))
    return make_error("body over board: outline_width_m " + std::to_string(style.outline_width_m) + " is negative");
  style_ = style;
  if (Status s = init_program(fill_, "body over board fill", kFillShader); !s) return s;
  if (Status s = init_program(hull_, "body over board hull", kHullShader); !s) return s;
  const GLuint f = fill_.program.id(), h = hull_.program.id();
  u_rim_rgb_ = glGetUniformLocation(f, "u_rim_rgb");
  u_rim_strength_ = glGetUniformLocation(f, "u_rim_strength");
  u_shadow_level_ = glGetUniformLocation(f, "u_shadow_level");
  u_light_dir_ = glGetUniformLocation(f, "u_light_dir");
  u_outline_rgb_ = glGetUniformLocation(h, "u_outline_rgb");
  u_ghost_rgb_ = glGetUniformLocation(h, "u_ghost_rgb");

  // One index buffer: the arm's triangles, the rest, the mouth.
  SplitIndices split = split_body_triangles(mesh, solid_joints(skeleton, style.pointing_elbow));
  std::vector<std::uint32_t> all = std::move(split.solid);
  solid_ = {0, static_cast<GLsizei>(all.size())};
  all.insert(all.end(), split.rest.begin(), split.rest.end());
  rest_ = {solid_.count, static_cast<GLsizei>(split.rest.size())};
  if (mesh.mouth.joint >= 0) {
    const auto* m = mesh.indices.data() + mesh.mouth.first_index;
    mouth_ = {static_cast<GLsizei>(all.size()), static_cast<GLsizei>(mesh.mouth.index_count)};
    all.insert(all.end(), m, m + mesh.mouth.index_count);
  }
  solid_count_ = solid_.count;
  mouth_shape_ = mesh.mouth;
  glBindVertexArray(vao_.create());
  glBindBuffer(GL_ARRAY_BUFFER, character.vertex_buffer());
  CharacterRenderer::set_vertex_layout();
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices_.create());
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(all.size() * sizeof(std::uint32_t)), all.data(),
               GL_STATIC_DRAW);
  glBindVertexArray(0);
  return check_gl("body over board: programs and indices");
}

void BodyOverBoard::use(const Program& p, const glm::mat4& wall_to_clip, float outline_m,
                        const BoardGeometry& board) const {
  glUseProgram(p.program.id());
  glUniformMatrix4fv(p.u_wall_to_clip, 1, GL_FALSE, glm::value_ptr(wall_to_clip));
  glUniform1f(p.u_outline_m, outline_m);
  glUniformMatrix4fv(p.u_model_pre, 1, GL_FALSE, glm::value_ptr(kIdentity));
  const auto lo = board.lower_left_wall_m;
  glUniform4f(p.u_board, static_cast<float>(lo.x()), static_cast<float>(lo.y()),
              static_cast<float>(lo.x() + board.width_m), static_cast<float>(lo.y() + board.height_m));
}

void BodyOverBoard::draw_range(const Program& p, Range r, Region region, float ghost_alpha) const {
  if (r.count == 0) return;
  glUniform1i(p.u_region, region);
  glUniform1f(p.u_ghost_alpha, ghost_alpha);
  glDrawElements(GL_TRIANGLES, r.count, GL_UNSIGNED_INT,
                 reinterpret_cast<const void*>(static_cast<std::size_t>(r.first) * sizeof(std::uint32_t)));
}

// u_model_pre is the identity (use()) but for the mouth's draw.
void BodyOverBoard::draw_rest(const Program& p, const CharacterPose& pose, float ghost_alpha) const {
  draw_range(p, rest_, kEverywhere, ghost_alpha);
  if (mouth_.count == 0) return;
  const glm::mat4 mouth = mouth_matrix(mouth_shape_, pose.mouth_open);
  glUniformMatrix4fv(p.u_model_pre, 1, GL_FALSE, glm::value_ptr(mouth));
  draw_range(p, mouth_, kEverywhere, ghost_alpha);
  glUniformMatrix4fv(p.u_model_pre, 1, GL_FALSE, glm::value_ptr(kIdentity));
}

// Light and outline: the arm first, marking its pixels over the board, where the rest will not go.
void BodyOverBoard::draw_arm_first() {
  set_stencil(GL_ALWAYS, kArmOnBoard, GL_REPLACE);
  draw_range(fill_, solid_, kOnBoard, 1.0f);
  set_stencil(GL_ALWAYS, 0, GL_KEEP);
  draw_range(fill_, solid_, kBesideBoard, 1.0f);
}

void BodyOverBoard::draw_rest_passes(const CharacterPose& pose) {
  if (style_.mode == BodyOverBoardMode::kOutline) {
    // Over the board alpha 0: the depth only, so that the hull shows just around the outside.
    blend_over();
    set_stencil(GL_NOTEQUAL, kArmOnBoard, GL_KEEP);
    draw_rest(fill_, pose, 0.0f);
    glDisable(GL_BLEND);
    return;
  }
  // Light: the nearest surface's depth, then that surface only, blended once per pixel.
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  set_stencil(GL_NOTEQUAL, kArmOnBoard, GL_KEEP);
  draw_rest(fill_, pose, 1.0f);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  blend_over();
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_FALSE);
  set_stencil(GL_EQUAL, 0, GL_INCR);
  draw_rest(fill_, pose, style_.light_alpha);
  glDepthMask(GL_TRUE);
  glDepthFunc(GL_LESS);
  glDisable(GL_BLEND);
}

void BodyOverBoard::draw_hull(const glm::mat4& wall_to_clip, const CharacterStyle& style, const BoardGeometry& board) {
  use(hull_, wall_to_clip, style.outline_width_m, board);
  glUniform3fv(u_outline_rgb_, 1, glm::value_ptr(style.outline_rgb));
  glUniform3fv(u_ghost_rgb_, 1, glm::value_ptr(style.outline_rgb));
  glCullFace(GL_FRONT);
  if (style_.mode == BodyOverBoardMode::kSolid) {
    set_stencil(GL_ALWAYS, 0, GL_KEEP);
    draw_range(hull_, {0, solid_.count + rest_.count}, kEverywhere, 1.0f);
    return;
  }
  // Once per pixel where nothing was drawn (INVERT: 255, neither 1 nor 2).
  set_stencil(GL_EQUAL, 0, GL_INVERT);
  draw_range(hull_, solid_, kEverywhere, 1.0f);  // the arm's own outline (width 0: hidden inside)
  if (style_.mode == BodyOverBoardMode::kLight) {
    blend_over();
    draw_range(hull_, rest_, kEverywhere, style_.light_alpha);
    glDisable(GL_BLEND);
    return;
  }
  // Outline: the rest's hull at the silhouette's width, over the board in its colour (one draw:
  // beside the board the dark rim is that much wider, which on the wall is no light either way).
  glUniform1f(hull_.u_outline_m, style_.outline_width_m);
  glUniform3fv(u_ghost_rgb_, 1, glm::value_ptr(style_.outline_rgb));
  draw_range(hull_, rest_, kEverywhere, 1.0f);
}

Status BodyOverBoard::draw(CharacterRenderer& character, const CharacterPose& pose, const glm::mat4& wall_to_clip,
                           bool mirrored, const CharacterStyle& style, const BoardGeometry& board) {
  if (Status s = character.bind_pose(pose); !s) return s;
  glBindVertexArray(vao_.id());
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
  if (style_.mode == BodyOverBoardMode::kSolid) {
    // Today's look: the nearest surface wins; the stencil tells the arm (2) from the rest (1).
    set_stencil(GL_ALWAYS, kRestDrawn, GL_REPLACE);
    draw_rest(fill_, pose, 1.0f);
    set_stencil(GL_ALWAYS, kArmOnBoard, GL_REPLACE);
    draw_range(fill_, solid_, kEverywhere, 1.0f);
  } else {
    draw_arm_first();
    draw_rest_passes(pose);
  }
  const bool outline = style_.mode == BodyOverBoardMode::kOutline;
  if (outline ? style_.outline_width_m > 0 : style.outline_width_m > 0) draw_hull(wall_to_clip, style, board);

  glBindVertexArray(0);
  glDisable(GL_STENCIL_TEST);
  glDisable(GL_CULL_FACE);
  glDisable(GL_DEPTH_TEST);
  return check_gl("body over board: draw");
}

void BodyOverBoard::begin_over_body() {
  glEnable(GL_STENCIL_TEST);
  set_stencil(GL_EQUAL, kRestDrawn, GL_KEEP);
}

void BodyOverBoard::end_over_body() { glDisable(GL_STENCIL_TEST); }

}  // namespace kiosk::render
