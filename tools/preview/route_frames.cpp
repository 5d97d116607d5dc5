#include "route_frames.hpp"

#include <filesystem>

#include "panels.hpp"
#include "planner/arm_chain.hpp"

namespace kiosk::preview {

const char* panel_label(planner::Variant v) {
  switch (v) {
    case planner::Variant::kIkOnly:
      return "IK only";
    case planner::Variant::kNoCorrection:
      return "no correction";
    case planner::Variant::kFull:
      return "full";
  }
  return "";
}

std::string poster_path(const Options& a) {
  if (!a.poster.empty()) return a.poster;
  const auto beside = std::filesystem::path(a.map).parent_path() / "poster.png";
  return std::filesystem::exists(beside) ? beside.string() : std::string();
}

render::RendererConfig stage_config(const Options& a, const RouteContent& c, int width, int height) {
  const map::BoardRecord& b = c.map.view().board();
  render::RendererConfig config;
  config.board.lower_left_wall_m = Eigen::Vector2d(0.0, b.lower_edge_m);
  config.board.width_m = b.width_m, config.board.height_m = b.height_m;
  config.calibration = render::default_stage_calibration(config.board, width, height);
  config.layout = render::default_overlay_layout(config.board);
  if (auto mode = render::body_over_board_mode(a.body_over_board)) config.body_over_board.mode = *mode;
  config.body_over_board.route_over_body = a.route_over_body;
  if (auto arm = planner::find_arm_chain(c.motion.skeleton(), c.motion.fingertip_joint()))
    config.body_over_board.pointing_elbow = arm->joints[static_cast<std::size_t>(arm->shoulder_index + 1)];
  return config;
}

Eigen::Vector3f visitor_of(const Options& a, const map::BoardRecord& b) {
  const Eigen::Vector2f xz = a.visitor_xz.value_or(Eigen::Vector2f(0.5f * b.width_m, 1.5f));
  return {xz.x(), 0.0f, xz.y()};
}

FrameComposer::FrameComposer(GlStage& stage, RouteOverlay& overlay, const Eigen::Vector3f& visitor, std::size_t panels)
    : stage_(&stage), overlay_(&overlay), frame_{int(panels) * stage.width(), stage.height(), {}} {
  frame_.rgba.assign(static_cast<std::size_t>(frame_.width) * frame_.height * 4, 0);
  const render::Homography& h = stage.renderer().homography();
  const Eigen::Vector2d feet(visitor.x(), 0.04);
  visitor_px_ = h.to_px(feet);
  visitor_radius_px_ = (h.to_px(feet + Eigen::Vector2d(0.04, 0)) - visitor_px_).norm();
}

Status FrameComposer::compose(const Playback& p, std::span<const VoiceTrack> voices, std::size_t tick) {
  for (std::size_t i = 0; i < p.variants.size(); ++i) {
    const PlayedTick& t = p.variants[i].ticks[tick];
    render::RenderFrame frame;
    render::CharacterPose pose{t.positions_m, t.rotations};
    render::Subtitles said;
    if (!voices.empty()) {
      const VoiceMoment m = voices[i].at(static_cast<double>(tick) / p.fps, t.explaining);
      pose.mouth_open = m.mouth_open;
      if (m.leg >= 0) said = {m.english, m.japanese};
    }
    frame.character = &pose;
    frame.show_poster = true;
    panel_text_ = label_.empty() ? std::string() : label_ + ", ";
    panel_text_ += panel_label(p.variants[i].variant);
    frame.overlays = overlay_->scene(t, panel_text_, voices.empty() ? nullptr : &said);
    if (Status s = stage_->draw(frame, panel_); !s) return s;
    draw_visitor_marker(panel_, visitor_px_, visitor_radius_px_);
    blit_panel(panel_, frame_, static_cast<int>(i) * stage_->width());
  }
  return {};
}

}  // namespace kiosk::preview
