// The offscreen display and the renderer together, set up once: the context is made current,
// the renderer built for the skeleton (in a standing bind pose when given) and the poster
// uploaded; then draw() renders one frame and reads it back into an image.
#pragma once

#include <memory>

#include "core/result.hpp"
#include "hal/display.hpp"
#include "render/image_io/png_image.hpp"
#include "render/renderer.hpp"

namespace kiosk::preview {

class GlStage {
 public:
  static Result<GlStage> open(const Skeleton& skeleton, const render::RendererConfig& config,
                              const render::BindPose* bind, const render::Image& poster, int width_px, int height_px);

  // Renders `frame` and reads it back; `out` is resized to the display's size.
  Status draw(const render::RenderFrame& frame, render::Image& out);
  render::Renderer& renderer() { return *renderer_; }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  std::unique_ptr<hal::Display> display_;
  std::unique_ptr<render::Renderer> renderer_;
  int width_ = 0, height_ = 0;
};

}  // namespace kiosk::preview
