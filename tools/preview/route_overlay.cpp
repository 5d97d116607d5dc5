#include "route_overlay.hpp"

#include <algorithm>

namespace kiosk::preview {
namespace {

Eigen::Vector3f point(const map::WorldPoint& p) { return {p.x_m, p.y_m, 0.0f}; }

Eigen::Vector3f marker_of(const map::MapView& map, std::uint32_t dest) {
  const map::DestinationRecord& d = map.destinations()[dest];
  return point(map.board_to_world(d.marker_u_m, d.marker_v_m));
}

}  // namespace

RouteOverlay::RouteOverlay(const RouteContent& content) : content_(&content), label_(1) {
  for (const map::Leg& leg : content.legs) {
    route_.push_back(point(leg.start_m));
    leg_length_m_.push_back((point(leg.end_m) - point(leg.start_m)).norm());
  }
  route_.push_back(point(content.legs.back().end_m));
  const map::MapView& map = content.map.view();
  // Labels are string_views into the map's string section, which outlives this object.
  markers_.push_back({render::MarkerKind::kYouAreHere, point(map.node_world(map.here_node())), "You are here"});
  if (content.from_dest != map::kNone)
    markers_.push_back({render::MarkerKind::kDestination, marker_of(map, content.from_dest),
                        map.text(map.destinations()[content.from_dest].name_en)});
  markers_.push_back({render::MarkerKind::kDestination, marker_of(map, content.to_dest),
                      map.text(map.destinations()[content.to_dest].name_en)});
  route_title_ = content.from_name() + " → " + content.to_name();
}

render::OverlayScene RouteOverlay::scene(const PlayedTick& tick, const std::string& panel_label,
                                         const render::Subtitles* subtitles) {
  render::OverlayScene s;
  s.route_world = route_;
  s.markers = markers_;
  label_[0] = panel_label;
  if (!panel_label.empty()) s.list = {label_, 0, route_title_};

  // One polyline through the legs up to the current one: the legs before it count as traced,
  // the current one as far as the finger has got.
  const int n = static_cast<int>(content_->legs.size());
  const int leg = std::min(tick.leg, n - 1);
  traced_.clear();
  if (leg >= 0) {
    float done_m = 0, total_m = 0;
    for (int i = 0; i <= leg; ++i) {
      traced_.push_back(route_[i]);
      total_m += leg_length_m_[i];
      done_m += i < leg ? leg_length_m_[i] : tick.leg_progress * leg_length_m_[i];
    }
    traced_.push_back(route_[leg + 1]);
    s.current_leg = {traced_, total_m > 0 ? done_m / total_m : 1.0f};
    if (tick.explaining) {
      s.subtitles = {content_->legs[leg].text_en, content_->legs[leg].text_ja};
      s.glow = {tick.phase == planner::Phase::kTrace, tick.target_m, 1.0f};
    }
  }
  if (subtitles != nullptr) s.subtitles = *subtitles;
  return s;
}

std::vector<std::string> RouteOverlay::strings() const {
  std::vector<std::string> all{route_title_, "IK only", "no correction", "full"};
  for (const map::Leg& leg : content_->legs) all.push_back(leg.text_en), all.push_back(leg.text_ja);
  for (const render::Marker& m : markers_) all.emplace_back(m.label);
  return all;
}

}  // namespace kiosk::preview
