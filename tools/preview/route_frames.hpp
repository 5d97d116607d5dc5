// What the route preview and the route sheet share: the stage the map's board is drawn on (the
// renderer's default framing, the board's body_over_board look, the motion's pointing arm),
// the poster it is drawn over, where the visitor stands, and one tick composed into a frame of
// one panel per variant (the visitor marked on the floor line).
#pragma once

#include <Eigen/Core>
#include <span>
#include <string>

#include "gl_stage.hpp"
#include "options.hpp"
#include "route_content.hpp"
#include "route_overlay.hpp"
#include "route_playback.hpp"
#include "voice_track.hpp"

namespace kiosk::preview {

const char* panel_label(planner::Variant v);

// --poster, else mapc's poster.png beside the map blob, else "" (the placeholder board).
std::string poster_path(const Options& a);

// The map's board, framed as the renderer's default stage frames it (an aligned projector),
// with --body-over-board / --route-over-body and the motion's pointing elbow (the planner's arm).
render::RendererConfig stage_config(const Options& a, const RouteContent& c, int width, int height);

// --visitor, else the board's centre 1.5 m out; on the floor (y = 0).
Eigen::Vector3f visitor_of(const Options& a, const map::BoardRecord& b);

class FrameComposer {
 public:
  FrameComposer(GlStage& stage, RouteOverlay& overlay, const Eigen::Vector3f& visitor, std::size_t panels);

  // `voices`: one track per variant, or empty (no voice: the legs' sentences as subtitles).
  Status compose(const Playback& p, std::span<const VoiceTrack> voices, std::size_t tick);
  const render::Image& frame() const { return frame_; }
  // Shown before the variant's name in each panel's label (the sheet's row); "" for none.
  void set_label(std::string label) { label_ = std::move(label); }

 private:
  GlStage* stage_;
  RouteOverlay* overlay_;
  render::Image panel_, frame_;
  Eigen::Vector2d visitor_px_;
  double visitor_radius_px_ = 0;
  std::string label_, panel_text_;
};

}  // namespace kiosk::preview
