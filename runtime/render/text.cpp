#include "render/text.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H
#include <hb-ft.h>
#include <hb.h>

#include <algorithm>
#include <array>
#include <unordered_map>
#include <vector>

#include "render/gl_util.hpp"

namespace kiosk::render {
namespace {

constexpr int kAtlasSize = 1024;
constexpr int kPadding = 2;
constexpr int kMipLevels = 6;  // 1024 .. 32: enough for text a few pixels high

// Uploads the atlas and its mip levels as RGBA8 (white, coverage in alpha), box-filtered on
// the CPU. Why not R8 and glGenerateMipmap: llvmpipe compiles a blit shader per context for
// glGenerateMipmap (about 100 ms of setup), and samples RGBA8 much faster than R8.
void upload_levels(const std::vector<std::uint8_t>& atlas, std::vector<std::uint8_t>& scratch, bool allocate,
                   int levels) {
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  if (allocate) glTexStorage2D(GL_TEXTURE_2D, levels, GL_RGBA8, kAtlasSize, kAtlasSize);
  std::vector<std::uint8_t> level(atlas);  // coverage of the current level
  scratch.resize(static_cast<std::size_t>(kAtlasSize) * kAtlasSize * 4);
  for (int l = 0, size = kAtlasSize; l < levels; ++l, size /= 2) {
    if (l > 0) {
      const int from = size * 2;
      for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
          const std::uint8_t* p = level.data() + (2 * y) * from + 2 * x;
          level[y * size + x] = static_cast<std::uint8_t>((p[0] + p[1] + p[from] + p[from + 1] + 2) / 4);
        }
    }
    for (int i = 0; i < size * size; ++i) {
      std::uint8_t* q = &scratch[static_cast<std::size_t>(i) * 4];
      q[0] = q[1] = q[2] = 255;
      q[3] = level[i];
    }
    glTexSubImage2D(GL_TEXTURE_2D, l, 0, 0, size, size, GL_RGBA, GL_UNSIGNED_BYTE, scratch.data());
  }
}

struct AtlasGlyph {
  int x = 0, y = 0, width = 0, height = 0;  // atlas pixels
  int left = 0, top = 0;                    // bearing from the pen on the baseline, pixels
};

}  // namespace

struct TextRenderer::Impl {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  hb_font_t* font = nullptr;
  hb_buffer_t* buffer = nullptr;
  int pixel_size = 48;
  std::vector<std::uint8_t> atlas = std::vector<std::uint8_t>(kAtlasSize * kAtlasSize, 0);
  std::vector<std::uint8_t> mip_scratch;
  std::unordered_map<std::uint32_t, AtlasGlyph> glyphs;
  int shelf_x = kPadding, shelf_y = kPadding, shelf_height = 0;
  bool dirty = true;
  GlTexture texture;

  ~Impl() {
    if (buffer) hb_buffer_destroy(buffer);
    if (font) hb_font_destroy(font);
    if (face) FT_Done_Face(face);
    if (library) FT_Done_FreeType(library);
  }

  const AtlasGlyph& glyph(std::uint32_t id);
  unsigned shape(std::string_view utf8);
};

const AtlasGlyph& TextRenderer::Impl::glyph(std::uint32_t id) {
  if (auto it = glyphs.find(id); it != glyphs.end()) return it->second;
  AtlasGlyph g;
  if (FT_Load_Glyph(face, id, FT_LOAD_DEFAULT) == 0 && FT_Render_Glyph(face->glyph, FT_RENDER_MODE_NORMAL) == 0) {
    const FT_Bitmap& bm = face->glyph->bitmap;
    g.width = static_cast<int>(bm.width);
    g.height = static_cast<int>(bm.rows);
    g.left = face->glyph->bitmap_left;
    g.top = face->glyph->bitmap_top;
    if (shelf_x + g.width + kPadding > kAtlasSize) {
      shelf_x = kPadding;
      shelf_y += shelf_height + kPadding;
      shelf_height = 0;
    }
    if (shelf_y + g.height + kPadding > kAtlasSize) {
      g.width = g.height = 0;  // atlas full: the glyph is skipped, not drawn over others
    } else {
      g.x = shelf_x;
      g.y = shelf_y;
      for (int row = 0; row < g.height; ++row)
        std::copy_n(bm.buffer + row * bm.pitch, g.width, atlas.data() + (g.y + row) * kAtlasSize + g.x);
      shelf_x += g.width + kPadding;
      shelf_height = std::max(shelf_height, g.height);
      dirty = true;
    }
  }
  return glyphs.emplace(id, g).first->second;
}

unsigned TextRenderer::Impl::shape(std::string_view utf8) {
  hb_buffer_clear_contents(buffer);
  hb_buffer_add_utf8(buffer, utf8.data(), static_cast<int>(utf8.size()), 0, static_cast<int>(utf8.size()));
  hb_buffer_guess_segment_properties(buffer);
  hb_shape(font, buffer, nullptr, 0);
  return hb_buffer_get_length(buffer);
}

TextRenderer::TextRenderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
TextRenderer::~TextRenderer() = default;

Result<std::unique_ptr<TextRenderer>> TextRenderer::open(const std::string& font_path, int face_index, int pixel_size) {
  auto impl = std::make_unique<Impl>();
  impl->pixel_size = pixel_size;
  if (FT_Init_FreeType(&impl->library) != 0) return make_error("text: FT_Init_FreeType failed");
  if (FT_New_Face(impl->library, font_path.c_str(), face_index, &impl->face) != 0)
    return make_error("text: " + font_path + ": FreeType cannot open face " + std::to_string(face_index) +
                      " (is fonts-noto-cjk installed?)");
  if (FT_Set_Pixel_Sizes(impl->face, 0, static_cast<FT_UInt>(pixel_size)) != 0)
    return make_error("text: " + font_path + ": FT_Set_Pixel_Sizes failed");
  impl->font = hb_ft_font_create_referenced(impl->face);
  impl->buffer = hb_buffer_create();
  if (!hb_buffer_allocation_successful(impl->buffer)) return make_error("text: hb_buffer_create failed");
  hb_buffer_pre_allocate(impl->buffer, 256);
  impl->glyphs.reserve(512);
  glBindTexture(GL_TEXTURE_2D, impl->texture.create());
  upload_levels(impl->atlas, impl->mip_scratch, true, kMipLevels);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, kMipLevels - 1);
  impl->dirty = false;
  if (Status s = check_gl("text: atlas texture"); !s) return s.error();
  return std::unique_ptr<TextRenderer>(new TextRenderer(std::move(impl)));
}

TextMetrics TextRenderer::prepare(std::string_view utf8, float em_m) {
  const unsigned n = impl_->shape(utf8);
  hb_glyph_info_t* info = hb_buffer_get_glyph_infos(impl_->buffer, nullptr);
  hb_glyph_position_t* pos = hb_buffer_get_glyph_positions(impl_->buffer, nullptr);
  TextMetrics m;
  m.glyph_count = static_cast<int>(n);
  const float metres_per_unit = em_m / (impl_->pixel_size * 64.0f);
  for (unsigned i = 0; i < n; ++i) {
    if (info[i].codepoint == 0) ++m.missing_glyphs;
    impl_->glyph(info[i].codepoint);
    m.width_m += pos[i].x_advance * metres_per_unit;
  }
  return m;
}

TextMetrics TextRenderer::draw(OverlayBatch& batch, std::string_view utf8, const Eigen::Vector2f& baseline, float em_m,
                               TextAlign align, Rgba colour) {
  const TextMetrics m = prepare(utf8, em_m);  // leaves the shaped glyphs in the buffer
  const unsigned n = hb_buffer_get_length(impl_->buffer);
  hb_glyph_info_t* info = hb_buffer_get_glyph_infos(impl_->buffer, nullptr);
  hb_glyph_position_t* pos = hb_buffer_get_glyph_positions(impl_->buffer, nullptr);
  const float px = em_m / impl_->pixel_size;  // metres per atlas pixel
  const float unit = px / 64.0f;              // metres per 26.6 unit
  float pen_x = baseline.x() - (align == TextAlign::kCentre  ? 0.5f * m.width_m
                                : align == TextAlign::kRight ? m.width_m
                                                             : 0.0f);
  float pen_y = baseline.y();
  constexpr float inv = 1.0f / kAtlasSize;
  for (unsigned i = 0; i < n; ++i) {
    const AtlasGlyph& g = impl_->glyph(info[i].codepoint);
    if (g.width > 0 && g.height > 0) {
      const float x0 = pen_x + pos[i].x_offset * unit + g.left * px;
      const float y1 = pen_y + pos[i].y_offset * unit + g.top * px;
      const float x1 = x0 + g.width * px, y0 = y1 - g.height * px;
      const float u0 = g.x * inv, u1 = (g.x + g.width) * inv;
      const float v0 = g.y * inv, v1 = (g.y + g.height) * inv;
      batch.quad({Eigen::Vector2f(x0, y0), Eigen::Vector2f(x1, y0), Eigen::Vector2f(x1, y1), Eigen::Vector2f(x0, y1)},
                 colour, ShapeKind::kText,
                 {Eigen::Vector2f(u0, v1), Eigen::Vector2f(u1, v1), Eigen::Vector2f(u1, v0), Eigen::Vector2f(u0, v0)});
    }
    pen_x += pos[i].x_advance * unit;
    pen_y += pos[i].y_advance * unit;
  }
  return m;
}

Status TextRenderer::upload() {
  if (!impl_->dirty) return {};
  glBindTexture(GL_TEXTURE_2D, impl_->texture.id());
  upload_levels(impl_->atlas, impl_->mip_scratch, false, kMipLevels);
  impl_->dirty = false;
  return check_gl("text: atlas upload");
}

GLuint TextRenderer::texture() const { return impl_->texture.id(); }

}  // namespace kiosk::render
