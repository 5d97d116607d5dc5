// OverlayBatch: everything flat on the wall (route, glow, markers, panels, text, the poster,
// the test pattern) as one stream of triangles in world metres, uploaded once per frame. Each
// vertex carries its colour and a shape kind: solid fills (panels) have a shader that only
// passes the colour through; anti-aliased lines, discs/rings and the soft glow share one
// texture-free shader; text (glyph atlas coverage) and the poster have their own. The stream is cut into runs of one
// shader, drawn in the order they were appended. (One shader with a branch per kind was 5x slower on llvmpipe, which
// evaluates both sides of a branch: every panel pixel paid for two trilinear texture fetches.)
// Capacity is reserved up front; a frame that stays inside it does not allocate.
#pragma once

#include <GLES3/gl3.h>

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "core/result.hpp"
#include "render/gpu_types.hpp"
#include "render/gl_util.hpp"

namespace kiosk::render {

struct Rgba {
  float r = 1, g = 1, b = 1, a = 1;
};

enum class ShapeKind : std::uint8_t { kSolid = 0, kText = 1, kDisc = 2, kGlow = 3, kPoster = 4, kLine = 5 };

struct OverlayVertex {
  float position[3];  // world metres (z = 0 on the wall)
  std::uint8_t colour[4];
  float uv[2];     // shape coordinates (disc/glow: -1..1; line: v across; text/poster: tex)
  float param[2];  // kind, inner radius (rings) as a fraction of the outer
};

class OverlayBatch {
 public:
  Status init(int reserve_vertices = 16384);

  void clear() {
    vertices_.clear();
    runs_.clear();
  }
  std::size_t size() const { return vertices_.size(); }

  // Shapes, all in wall metres (z = 0) unless a z is given.
  void quad(const std::array<Eigen::Vector2f, 4>& corners, Rgba colour, ShapeKind kind = ShapeKind::kSolid,
            const std::array<Eigen::Vector2f, 4>& uv = {Eigen::Vector2f(0, 0), Eigen::Vector2f(1, 0),
                                                        Eigen::Vector2f(1, 1), Eigen::Vector2f(0, 1)});
  void rect(const Eigen::Vector2f& min, const Eigen::Vector2f& max, Rgba colour);
  void line(const Eigen::Vector2f& a, const Eigen::Vector2f& b, float width_m, Rgba colour);
  void disc(const Eigen::Vector2f& centre, float radius_m, Rgba colour, float inner_fraction = 0);
  void glow(const Eigen::Vector2f& centre, float radius_m, Rgba colour);
  // A rectangle outline drawn with lines of width_m.
  void frame(const Eigen::Vector2f& min, const Eigen::Vector2f& max, float width_m, Rgba colour);

  // Uploads the stream once per frame, then draws [first, first + count) with blending.
  Status upload();
  Status draw(std::size_t first, std::size_t count, const glm::mat4& wall_to_clip, GLuint atlas_texture,
              GLuint poster_texture);

 private:
  enum Family : std::uint8_t { kFlat, kShapes, kGlyphs, kImage, kFamilies };
  struct Run {
    Family family;
    std::size_t first, count;
  };
  struct Program {
    GlProgram program;
    GLint u_wall_to_clip = -1, u_texture = -1;
  };
  void push(const Eigen::Vector2f& p, Rgba c, const Eigen::Vector2f& uv, ShapeKind kind, float inner);

  std::vector<OverlayVertex> vertices_;
  std::vector<Run> runs_;
  Program programs_[kFamilies];
  GlVertexArray vao_;
  GlBuffer buffer_;
  std::size_t buffer_capacity_ = 0;
};

}  // namespace kiosk::render
