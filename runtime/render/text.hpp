// Text on the wall: FreeType rasterises glyphs into one R8 atlas texture (shelf-packed, with
// mipmaps), HarfBuzz shapes UTF-8 strings (Latin and Japanese alike; script and direction are
// guessed per string), and the glyph quads go into an OverlayBatch in wall metres. The font is
// Noto Sans CJK from Debian's fonts-noto-cjk (face 0 of the .ttc is the JP face, which has
// Latin too). A glyph is rasterised the first time it is drawn; call prepare() for the strings
// of a scene ahead of the real-time loop so that steady frames do not allocate.
#pragma once

#include <GLES3/gl3.h>

#include <Eigen/Core>
#include <memory>
#include <string>
#include <string_view>

#include "core/result.hpp"
#include "render/overlay_batch.hpp"

namespace kiosk::render {

// Where Debian's fonts-noto-cjk puts the sans face.
inline constexpr const char* kDefaultFontPath = "/usr/share/fonts/opentype/noto/NotoSansCJK-Regular.ttc";

enum class TextAlign { kLeft, kCentre, kRight };

struct TextMetrics {
  float width_m = 0;  // advance width of the whole string
  int glyph_count = 0;
  int missing_glyphs = 0;  // glyphs the font does not have (drawn as .notdef boxes)
};

class TextRenderer {
 public:
  // Opens the font and creates the atlas texture (needs a current GLES 3.0 context).
  static Result<std::unique_ptr<TextRenderer>> open(const std::string& font_path, int face_index = 0,
                                                    int pixel_size = 48);
  ~TextRenderer();
  TextRenderer(const TextRenderer&) = delete;
  TextRenderer& operator=(const TextRenderer&) = delete;

  // Lays out one line with its baseline starting at (aligned to) `baseline_wall_m`, glyphs
  // em_m metres per em, and appends the quads to `batch`.
  TextMetrics draw(OverlayBatch& batch, std::string_view utf8, const Eigen::Vector2f& baseline_wall_m, float em_m,
                   TextAlign align, Rgba colour);
  // Shapes and measures without drawing; rasterises any new glyphs into the atlas.
  TextMetrics prepare(std::string_view utf8, float em_m);

  // Sends newly rasterised glyphs to the texture (no-op when nothing changed).
  Status upload();
  GLuint texture() const;

 private:
  struct Impl;
  explicit TextRenderer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace kiosk::render
