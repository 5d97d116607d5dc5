// The overlays of one tick of a route explanation, on the renderer's plain inputs: the whole
// route faint; the legs explained so far solid, the current one revealed as far as the
// fingertip has traced it; a glow at the pointed spot while tracing; "you are here" (the
// map's here node) and the destination (its marker position; the start too when it is a
// destination); the current leg's sentence (or what the voice says) as EN/JA subtitles; and a panel label in the
// list's place left of the board (the list itself is only shown during selection).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "render/overlays.hpp"
#include "route_content.hpp"
#include "route_playback.hpp"

namespace kiosk::preview {

class RouteOverlay {
 public:
  explicit RouteOverlay(const RouteContent& content);

  // The scene points into this object and into `content`: valid until the next call.
  // `subtitles`: what the voice is saying (tools/preview/voice_track), or null for the leg's
  // two sentences whole while it is explained.
  render::OverlayScene scene(const PlayedTick& tick, const std::string& panel_label,
                             const render::Subtitles* subtitles = nullptr);
  // Every string the overlays can show, for Renderer::prepare_text.
  std::vector<std::string> strings() const;

 private:
  const RouteContent* content_;
  std::vector<render::Marker> markers_;
  std::string route_title_;
  std::vector<std::string> label_;  // the list's one item
};

}  // namespace kiosk::preview
