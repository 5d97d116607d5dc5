#include "render/overlay_batch.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <glm/gtc/type_ptr.hpp>

namespace kiosk::render {
namespace {

constexpr const char* kVertexShader = R"(#version 300 es
uniform mat4 u_wall_to_clip;
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec4 a_colour;
layout(location = 2) in vec2 a_uv;
layout(location = 3) in vec2 a_param;
out vec4 v_colour;
out vec2 v_uv;
flat out vec2 v_param;
void main() {
  v_colour = a_colour;
  v_uv = a_uv;
  v_param = a_param;
  gl_Position = u_wall_to_clip * vec4(a_position, 1.0);
}
)";

constexpr const char* kFlatFragmentShader = R"(#version 300 es
precision mediump float;
in vec4 v_colour;
out vec4 o_colour;
void main() { o_colour = v_colour; }
)";

constexpr const char* kShapesFragmentShader = R"(#version 300 es
precision mediump float;
in vec4 v_colour;
in vec2 v_uv;
flat in vec2 v_param;
out vec4 o_colour;
float edge(float d) { return clamp(d / max(fwidth(d), 1e-4) + 0.5, 0.0, 1.0); }
void main() {
  vec4 c = v_colour;
  int kind = int(v_param.x + 0.5);
  if (kind == 2) {
    float r = length(v_uv);
    c.a *= edge(1.0 - r) * (v_param.y > 0.0 ? edge(r - v_param.y) : 1.0);
  } else if (kind == 3) {
    c.a *= clamp(exp(-3.5 * dot(v_uv, v_uv)) - 0.03, 0.0, 1.0);
  } else if (kind == 5) {
    c.a *= edge(1.0 - abs(v_uv.y));
  }
  o_colour = c;
}
)";

constexpr const char* kGlyphsFragmentShader = R"(#version 300 es
precision mediump float;
uniform sampler2D u_texture;
in vec4 v_colour;
in vec2 v_uv;
out vec4 o_colour;
void main() { o_colour = v_colour * texture(u_texture, v_uv); }  // atlas: white, alpha = coverage
)";

constexpr const char* kImageFragmentShader = R"(#version 300 es
precision mediump float;
uniform sampler2D u_texture;
in vec4 v_colour;
in vec2 v_uv;
out vec4 o_colour;
void main() { o_colour = v_colour * texture(u_texture, v_uv); }
)";

std::uint8_t to_byte(float v) { return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); }

}  // namespace

Status OverlayBatch::init(int reserve_vertices) {
  const char* names[kFamilies] = {"overlays (flat)", "overlays (shapes)", "overlays (text)", "overlays (image)"};
  const char* sources[kFamilies] = {kFlatFragmentShader, kShapesFragmentShader, kGlyphsFragmentShader,
                                    kImageFragmentShader};
  for (int f = 0; f < kFamilies; ++f) {
    auto program = build_program(names[f], kVertexShader, sources[f]);
    if (!program) return program.error();
    programs_[f].program.reset(*program);
    programs_[f].u_wall_to_clip = glGetUniformLocation(*program, "u_wall_to_clip");
    programs_[f].u_texture = glGetUniformLocation(*program, "u_texture");
  }
  runs_.reserve(256);
  vertices_.reserve(static_cast<std::size_t>(reserve_vertices));
  glBindVertexArray(vao_.create());
  glBindBuffer(GL_ARRAY_BUFFER, buffer_.create());
  buffer_capacity_ = static_cast<std::size_t>(reserve_vertices);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(buffer_capacity_ * sizeof(OverlayVertex)), nullptr,
               GL_DYNAMIC_DRAW);
  const GLsizei stride = sizeof(OverlayVertex);
  auto at = [](std::size_t offset) { return reinterpret_cast<const void*>(offset); };
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, at(offsetof(OverlayVertex, position)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_UNSIGNED_BYTE, GL_TRUE, stride, at(offsetof(OverlayVertex, colour)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, stride, at(offsetof(OverlayVertex, uv)));
  glEnableVertexAttribArray(3);
  glVertexAttribPointer(3, 2, GL_FLOAT, GL_FALSE, stride, at(offsetof(OverlayVertex, param)));
  glBindVertexArray(0);
  return check_gl("overlays: init");
}

void OverlayBatch::push(const Eigen::Vector2f& p, Rgba c, const Eigen::Vector2f& uv, ShapeKind kind, float inner) {
  const Family family = kind == ShapeKind::kText     ? kGlyphs
                        : kind == ShapeKind::kPoster ? kImage
                        : kind == ShapeKind::kSolid  ? kFlat
                                                     : kShapes;
  if (runs_.empty() || runs_.back().family != family) runs_.push_back(Run{family, vertices_.size(), 0});
  ++runs_.back().count;
  OverlayVertex v{{p.x(), p.y(), 0.0f},
                  {to_byte(c.r), to_byte(c.g), to_byte(c.b), to_byte(c.a)},
                  {uv.x(), uv.y()},
                  {static_cast<float>(kind), inner}};
  vertices_.push_back(v);
}

void OverlayBatch::quad(const std::array<Eigen::Vector2f, 4>& p, Rgba c, ShapeKind kind,
                        const std::array<Eigen::Vector2f, 4>& uv) {
  for (int i : {0, 1, 2, 0, 2, 3}) push(p[i], c, uv[i], kind, 0);
}

void OverlayBatch::rect(const Eigen::Vector2f& min, const Eigen::Vector2f& max, Rgba c) {
  quad({min, Eigen::Vector2f(max.x(), min.y()), max, Eigen::Vector2f(min.x(), max.y())}, c);
}

void OverlayBatch::line(const Eigen::Vector2f& a, const Eigen::Vector2f& b, float width_m, Rgba c) {
  const Eigen::Vector2f d = b - a;
  const float length = d.norm();
  if (length < 1e-6f) return;
  const Eigen::Vector2f n = Eigen::Vector2f(-d.y(), d.x()) / length * (0.5f * width_m);
  quad({a - n, b - n, b + n, a + n}, c, ShapeKind::kLine,
       {Eigen::Vector2f(0, -1), Eigen::Vector2f(1, -1), Eigen::Vector2f(1, 1), Eigen::Vector2f(0, 1)});
}

void OverlayBatch::disc(const Eigen::Vector2f& centre, float radius_m, Rgba c, float inner) {
  const Eigen::Vector2f r(radius_m, radius_m);
  const std::array<Eigen::Vector2f, 4> p{centre - r, centre + Eigen::Vector2f(radius_m, -radius_m), centre + r,
                                         centre + Eigen::Vector2f(-radius_m, radius_m)};
  const std::array<Eigen::Vector2f, 4> uv{Eigen::Vector2f(-1, -1), Eigen::Vector2f(1, -1), Eigen::Vector2f(1, 1),
                                          Eigen::Vector2f(-1, 1)};
  for (int i : {0, 1, 2, 0, 2, 3}) push(p[i], c, uv[i], ShapeKind::kDisc, inner);
}

void OverlayBatch::glow(const Eigen::Vector2f& centre, float radius_m, Rgba c) {
  const Eigen::Vector2f r(radius_m, radius_m);
  const std::array<Eigen::Vector2f, 4> p{centre - r, centre + Eigen::Vector2f(radius_m, -radius_m), centre + r,
                                         centre + Eigen::Vector2f(-radius_m, radius_m)};
  const std::array<Eigen::Vector2f, 4> uv{Eigen::Vector2f(-1, -1), Eigen::Vector2f(1, -1), Eigen::Vector2f(1, 1),
                                          Eigen::Vector2f(-1, 1)};
  for (int i : {0, 1, 2, 0, 2, 3}) push(p[i], c, uv[i], ShapeKind::kGlow, 0);
}

void OverlayBatch::frame(const Eigen::Vector2f& min, const Eigen::Vector2f& max, float w, Rgba c) {
  const float h = 0.5f * w;
  rect(Eigen::Vector2f(min.x() - h, min.y() - h), Eigen::Vector2f(max.x() + h, min.y() + h), c);
  rect(Eigen::Vector2f(min.x() - h, max.y() - h), Eigen::Vector2f(max.x() + h, max.y() + h), c);
  rect(Eigen::Vector2f(min.x() - h, min.y() + h), Eigen::Vector2f(min.x() + h, max.y() - h), c);
  rect(Eigen::Vector2f(max.x() - h, min.y() + h), Eigen::Vector2f(max.x() + h, max.y() - h), c);
}

Status OverlayBatch::upload() {
  glBindBuffer(GL_ARRAY_BUFFER, buffer_.id());
  if (vertices_.size() > buffer_capacity_) {  // grows rarely; not on a steady frame
    buffer_capacity_ = vertices_.capacity();
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(buffer_capacity_ * sizeof(OverlayVertex)), nullptr,
                 GL_DYNAMIC_DRAW);
  }
  if (!vertices_.empty())
    glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(vertices_.size() * sizeof(OverlayVertex)),
                    vertices_.data());
  return check_gl("overlays: upload");
}

Status OverlayBatch::draw(std::size_t first, std::size_t count, const glm::mat4& wall_to_clip, GLuint atlas,
                          GLuint poster) {
  if (count == 0) return {};
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glBindVertexArray(vao_.id());
  glActiveTexture(GL_TEXTURE0);
  const std::size_t last = first + count;
  int bound = -1;
  for (const Run& run : runs_) {
    const std::size_t a = std::max(run.first, first), b = std::min(run.first + run.count, last);
    if (a >= b) continue;
    const Program& p = programs_[run.family];
    if (bound != run.family) {
      glUseProgram(p.program.id());
      glUniformMatrix4fv(p.u_wall_to_clip, 1, GL_FALSE, glm::value_ptr(wall_to_clip));
      if (run.family == kGlyphs || run.family == kImage) {
        glBindTexture(GL_TEXTURE_2D, run.family == kGlyphs ? atlas : poster);
        glUniform1i(p.u_texture, 0);
      }
      bound = run.family;
    }
    glDrawArrays(GL_TRIANGLES, static_cast<GLint>(a), static_cast<GLsizei>(b - a));
  }
  glBindVertexArray(0);
  glDisable(GL_BLEND);
  return check_gl("overlays: draw");
}

}  // namespace kiosk::render
