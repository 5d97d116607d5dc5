#include "render/poster.hpp"

#include <string>

namespace kiosk::render {

Status PosterTexture::set(std::span<const std::uint8_t> rgba, int width_px, int height_px) {
  if (width_px <= 0 || height_px <= 0 || rgba.size() != static_cast<std::size_t>(width_px) * height_px * 4)
    return make_error("poster: " + std::to_string(rgba.size()) + " bytes do not make a " + std::to_string(width_px) +
                      "x" + std::to_string(height_px) + " RGBA image");
  GLint max_size = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
  if (width_px > max_size || height_px > max_size)
    return make_error("poster: " + std::to_string(width_px) + "x" + std::to_string(height_px) +
                      " is larger than GL_MAX_TEXTURE_SIZE " + std::to_string(max_size));
  if (texture_.id() == 0) texture_.create();
  glBindTexture(GL_TEXTURE_2D, texture_.id());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width_px, height_px, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glGenerateMipmap(GL_TEXTURE_2D);
  loaded_ = true;
  return check_gl("poster: texture upload");
}

void PosterTexture::draw(OverlayBatch& batch, const BoardGeometry& board) const {
  if (!loaded_) return;
  const auto c = board.corners_wall_m();
  // Row 0 of the image is the top of the board: v = 0 at the upper corners.
  batch.quad({c[0].cast<float>(), c[1].cast<float>(), c[2].cast<float>(), c[3].cast<float>()}, Rgba{1, 1, 1, 1},
             ShapeKind::kPoster,
             {Eigen::Vector2f(0, 1), Eigen::Vector2f(1, 1), Eigen::Vector2f(1, 0), Eigen::Vector2f(0, 0)});
}

}  // namespace kiosk::render
