#include "route_overlay.hpp"

#include <algorithm>

namespace kiosk::preview {
RouteOverlay::RouteOverlay(const RouteContent& content) : content_(&content), label_(1) {
  const map::MapView& map = content.map.view();
  const planner::RouteExplanation& route = content.route;
  // Labels are string_views into the map's string section, which outlives this object.
  markers_.push_back({render::MarkerKind::kYouAreHere, route.here_world, "You are here"});
  if (route.from != map::kNone)
    markers_.push_back(
        {render::MarkerKind::kDestination, route.from_marker_world, map.text(map.destinations()[route.from].name_en)});
  markers_.push_back(
      {render::MarkerKind::kDestination, route.to_marker_world, map.text(map.destinations()[route.to].name_en)});
  route_title_ = content.from_name() + " → " + content.to_name();
}

render::OverlayScene RouteOverlay::scene(const PlayedTick& tick, const std::string& panel_label,
                                         const render::Subtitles* subtitles) {
  render::OverlayScene s;
  s.route_world = content_->route.polyline;
  s.markers = markers_;
  label_[0] = panel_label;
  if (!panel_label.empty()) s.list = {label_, 0, route_title_};

  // The legs up to the current one: those before it traced, the current one as far as the
  // finger has got.
  const planner::RouteExplanation& route = content_->route;
  const int leg = std::min(tick.trace.leg(), static_cast<int>(route.legs.size()) - 1);
  if (leg >= 0) {
    s.current_leg = {tick.trace.traced_polyline(route), tick.trace.traced_share(route)};
    if (tick.explaining) {
      s.subtitles = {route.legs[leg].text_en, route.legs[leg].text_ja};
      s.glow = {tick.phase == planner::Phase::kTrace, tick.target_m, 1.0f};
    }
  }
  if (subtitles != nullptr) s.subtitles = *subtitles;
  return s;
}

std::vector<std::string> RouteOverlay::strings() const {
  std::vector<std::string> all{route_title_, "IK only", "no correction", "full"};
  for (const map::Leg& leg : content_->route.legs) all.push_back(leg.text_en), all.push_back(leg.text_ja);
  for (const render::Marker& m : markers_) all.emplace_back(m.label);
  return all;
}

}  // namespace kiosk::preview
