// The map poster as a texture under everything else, so that a preview looks like the wall.
// The appliance does not draw it (the printed map is really there); tools/preview does.
#pragma once

#include <GLES3/gl3.h>

#include <cstdint>
#include <span>

#include "core/result.hpp"
#include "render/gl_util.hpp"
#include "render/overlay_batch.hpp"
#include "render/projection.hpp"

namespace kiosk::render {

class PosterTexture {
 public:
  // RGBA8 pixels, row 0 at the top (as PNG stores them); the poster spans the whole board.
  Status set(std::span<const std::uint8_t> rgba, int width_px, int height_px);
  bool loaded() const { return loaded_; }
  GLuint texture() const { return texture_.id(); }
  void draw(OverlayBatch& batch, const BoardGeometry& board) const;

 private:
  GlTexture texture_;
  bool loaded_ = false;
};

}  // namespace kiosk::render
