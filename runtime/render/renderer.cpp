#include "render/renderer.hpp"

#include "render/test_pattern.hpp"

namespace kiosk::render {

Result<std::unique_ptr<Renderer>> Renderer::create(const Skeleton& skeleton, const RendererConfig& config,
                                                   const BindPose* bind) {
  std::unique_ptr<Renderer> r(new Renderer());
  if (Status s = r->init(skeleton, config, bind); !s) return s.error();
  return r;
}

Status Renderer::init(const Skeleton& skeleton, const RendererConfig& config, const BindPose* bind) {
  config_ = config;
  auto h = solve_board_homography(config.board, config.calibration);
  if (!h) return h.error();
  homography_ = *h;
  auto mesh = build_mannequin(skeleton, MannequinOptions{}, bind);
  if (!mesh) return mesh.error();
  mesh_ = std::move(*mesh);
  if (Status s = character_.init(mesh_); !s) return s;
  if (!config.body_over_board.plain()) {
    if (Status s = body_over_board_.init(skeleton, mesh_, character_, config.body_over_board); !s) return s;
  }
  if (Status s = batch_.init(); !s) return s;
  auto text = TextRenderer::open(config.font_path, config.font_face_index);
  if (!text) return text.error();
  text_ = std::move(*text);
  return {};
}

Status Renderer::set_calibration(const ProjectorCalibration& calibration) {
  auto h = solve_board_homography(config_.board, calibration);
  if (!h) return h.error();
  homography_ = *h;
  config_.calibration = calibration;
  return {};
}

Status Renderer::set_poster(std::span<const std::uint8_t> rgba, int width_px, int height_px) {
  return poster_.set(rgba, width_px, height_px);
}

void Renderer::prepare_text(std::string_view utf8) { text_->prepare(utf8, 1.0f); }

Status Renderer::render(const RenderFrame& frame, const RenderTarget& target) {
  if (target.width_px <= 0 || target.height_px <= 0) return make_error("render: target size must be positive");
  const ProjectorCalibration& cal = config_.calibration;
  const auto wall_to_clip = homography_.wall_to_clip(cal.width_px, cal.height_px);
  glBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer);
  glViewport(0, 0, target.width_px, target.height_px);
  glDepthMask(GL_TRUE);
  const Rgba& bg = config_.background;
  glClearColor(bg.r, bg.g, bg.b, bg.a);
  const bool plain = config_.body_over_board.plain();
  if (!plain) {
    glStencilMask(0xFF);
    glClearStencil(0);
  }
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | (plain ? 0 : GL_STENCIL_BUFFER_BIT));

  batch_.clear();
  if (frame.calibration != nullptr) return render_calibration(*frame.calibration);
  if (frame.test_pattern) {
    draw_test_pattern(batch_, *text_, config_.board, homography_, cal.width_px, cal.height_px);
    // The frame's overlays over the pattern (a self-test's readings); an empty scene adds nothing.
    draw_route_layer(batch_, *text_, frame.overlays, config_.layout, config_.overlay_style);
    draw_ui_layer(batch_, *text_, frame.overlays, config_.layout, config_.overlay_style);
    if (Status s = text_->upload(); !s) return s;
    if (Status s = batch_.upload(); !s) return s;
    return batch_.draw(0, batch_.size(), wall_to_clip, text_->texture(), poster_.texture());
  }
  if (frame.show_poster) poster_.draw(batch_, config_.board);
  const std::size_t route = batch_.size();
  draw_route_layer(batch_, *text_, frame.overlays, config_.layout, config_.overlay_style);
  const std::size_t under = batch_.size();
  draw_ui_layer(batch_, *text_, frame.overlays, config_.layout, config_.overlay_style);
  if (Status s = text_->upload(); !s) return s;
  if (Status s = batch_.upload(); !s) return s;
  if (Status s = batch_.draw(0, under, wall_to_clip, text_->texture(), poster_.texture()); !s) return s;
  if (frame.character != nullptr) {
    const Status s = stage_ ? stage_->draw(*frame.character, wall_to_clip, homography_.mirrored(), config_.character)
                            : draw_character(*frame.character, wall_to_clip);
    if (!s) return s;
    if (config_.body_over_board.route_pass()) {
      BodyOverBoard::begin_over_body();
      Status over = batch_.draw(route, under - route, wall_to_clip, text_->texture(), poster_.texture());
      BodyOverBoard::end_over_body();
      if (!over) return over;
    }
  }
  return batch_.draw(under, batch_.size() - under, wall_to_clip, text_->texture(), poster_.texture());
}

Status Renderer::draw_character(const CharacterPose& pose, const glm::mat4& wall_to_clip) {
  const bool mirrored = homography_.mirrored();
  if (config_.body_over_board.plain()) return character_.draw(pose, wall_to_clip, mirrored, config_.character);
  return body_over_board_.draw(character_, pose, wall_to_clip, mirrored, config_.character, config_.board);
}

// The wall part (check pattern) through the homography, then the pixel layer over it.
Status Renderer::render_calibration(const CalibrationScreen& screen) {
  const ProjectorCalibration& cal = config_.calibration;
  if (screen.mode == CalibrationScreen::Mode::kCheck) draw_check_pattern(batch_, *text_, config_.board, screen.marks);
  const std::size_t wall = batch_.size();
  draw_calibration_pixels(batch_, *text_, screen, cal.width_px, cal.height_px);
  if (Status s = text_->upload(); !s) return s;
  if (Status s = batch_.upload(); !s) return s;
  const auto wall_to_clip = homography_.wall_to_clip(cal.width_px, cal.height_px);
  if (Status s = batch_.draw(0, wall, wall_to_clip, text_->texture(), poster_.texture()); !s) return s;
  return batch_.draw(wall, batch_.size() - wall, pixel_layer_to_clip(cal.width_px, cal.height_px), text_->texture(),
                     poster_.texture());
}

Status Renderer::use_character(const character::CharacterView& character, const Skeleton& capture,
                               int capture_fingertip) {
  // The light / outline body and the route over it are cut from the mannequin's mesh (the arm's
  // triangles, the stencil); a compiled character has no such split yet.
  if (!config_.body_over_board.plain())
    return make_error("[display] body_over_board \"" + std::string(body_over_board_name(config_.body_over_board.mode)) +
                      "\" / route_over_body are drawn for the mannequin only ([guide] character = \"mannequin\")");
  auto stage = CharacterStage::create(character, capture, capture_fingertip);
  if (!stage) return stage.error();
  stage_ = std::move(*stage);
  return {};
}

}  // namespace kiosk::render
