#include "gl_stage.hpp"

#include "hal/display_offscreen/offscreen_display.hpp"

namespace kiosk::preview {

Result<GlStage> GlStage::open(const Skeleton& skeleton, const render::RendererConfig& config,
                              const render::BindPose* bind, const render::Image& poster, int width_px, int height_px) {
  GlStage stage;
  auto display = hal::open_offscreen_display({width_px, height_px, hal::EglPlatform::kSurfaceless});
  if (!display) return display.error();
  stage.display_ = std::move(*display);
  if (Status s = stage.display_->begin_frame(); !s) return s.error();
  auto renderer = render::Renderer::create(skeleton, config, bind);
  if (!renderer) return renderer.error();
  stage.renderer_ = std::move(*renderer);
  if (Status s = stage.renderer_->set_poster(poster.rgba, poster.width, poster.height); !s) return s.error();
  const auto size = stage.display_->size();
  stage.width_ = size.width_px, stage.height_ = size.height_px;
  return stage;
}

Status GlStage::draw(const render::RenderFrame& frame, render::Image& out) {
  if (Status s = display_->begin_frame(); !s) return s;
  if (Status s = renderer_->render(frame, {display_->framebuffer(), width_, height_}); !s) return s;
  if (Status s = display_->present(); !s) return s;
  out.width = width_, out.height = height_;
  out.rgba.resize(static_cast<std::size_t>(width_) * height_ * 4);
  return display_->read_pixels(out.rgba);
}

}  // namespace kiosk::preview
