#include "guide_scene.hpp"

#include "planner/route_segments.hpp"

#include <algorithm>

namespace kiosk::firmware {
namespace {

Eigen::Vector3f on_wall(const map::WorldPoint& p) { return {p.x_m, p.y_m, 0.0f}; }

}  // namespace

GuideScene::GuideScene(const Content& content) : content_(&content) {
  const map::MapView& map = content.map.view();
  markers_.push_back({render::MarkerKind::kYouAreHere, on_wall(map.node_world(map.here_node())), "You are here"});
  markers_.push_back({render::MarkerKind::kDestination, Eigen::Vector3f::Zero(), ""});
  std::size_t longest = 0;
  for (const PlannedRoute& r : content.routes) longest = std::max(longest, r.polyline.size());
  traced_.reserve(longest + 1);
  for (const std::string& name : content.names_en) {
    confirm_titles_.push_back("Did you say \"" + name + "\"?  select = yes, back = no");
    destination_title_.push_back("The way to " + name);
  }
}

std::vector<std::string> GuideScene::strings() const {
  std::vector<std::string> all{list_title_, listening_title_, "You are here"};
  all.insert(all.end(), confirm_titles_.begin(), confirm_titles_.end());
  all.insert(all.end(), destination_title_.begin(), destination_title_.end());
  all.insert(all.end(), content_->names_en.begin(), content_->names_en.end());
  for (const PlannedRoute& r : content_->routes)
    for (const map::Leg& leg : r.legs) all.push_back(leg.text_en), all.push_back(leg.text_ja);
  return all;
}

void GuideScene::list_overlay(const SceneInputs& in, render::OverlayScene& s) {
  const GuideStateMachine& m = *in.machine;
  const int n = static_cast<int>(content_->names_en.size());
  const int rows = std::min(kListRows, n);
  const int first = std::clamp(m.highlighted() - rows / 2, 0, n - rows);
  s.list.items = std::span<const std::string>(content_->names_en).subspan(static_cast<std::size_t>(first), static_cast<std::size_t>(rows));
  s.list.highlighted = m.highlighted() - first;
  s.list.title = in.listening ? listening_title_ : list_title_;
  if (m.state() == GuideState::kConfirm && m.confirming() >= 0) {
    s.list.title = confirm_titles_[static_cast<std::size_t>(m.confirming())];
    const PlannedRoute& r = content_->routes[static_cast<std::size_t>(m.confirming())];
    if (!r.polyline.empty()) s.route_world = r.polyline;
  }
}

void GuideScene::route_overlay(const PlannedRoute& route, const SceneInputs& in, render::OverlayScene& s) {
  s.route_world = route.polyline;
  markers_[1].position_world = route.polyline.empty() ? markers_[0].position_world : route.polyline.back();
  markers_[1].label = content_->names_en[route.destination];
  s.markers = markers_;
  const planner::TickOutput& pose = *in.pose;
  const int n = static_cast<int>(route.legs.size());
  if (!in.explaining || pose.leg < 0 || n == 0) return;
  const int leg = std::min<int>(pose.leg, n - 1);
  // One polyline through the legs up to the current one, revealed as far as the finger got.
  traced_.clear();
  float done_m = 0, total_m = 0;
  const float progress = pose.phase == planner::Phase::kTrace ? planner::progress_along(route.legs[leg], pose.target_world_m) : 0.0f;
  for (int i = 0; i <= leg; ++i) {
    traced_.push_back(route.polyline[i]);
    total_m += route.leg_length_m[i];
    done_m += i < leg ? route.leg_length_m[i] : progress * route.leg_length_m[i];
  }
  traced_.push_back(route.polyline[leg + 1]);
  s.current_leg = {traced_, total_m > 0 ? done_m / total_m : 1.0f};
  if (!in.voiced) s.subtitles = {route.legs[leg].text_en, route.legs[leg].text_ja};
  else if (in.spoken_leg >= 0 && in.spoken_leg < n) s.subtitles = {in.spoken_en, route.legs[in.spoken_leg].text_ja};
  s.glow = {pose.phase == planner::Phase::kTrace, pose.target_world_m, std::clamp(pose.correction_weight * 1.5f, 0.3f, 1.0f)};
}

render::OverlayScene GuideScene::everything() {
  render::OverlayScene s;
  const PlannedRoute* longest = &content_->routes.front();
  for (const PlannedRoute& r : content_->routes)
    if (r.legs.size() > longest->legs.size()) longest = &r;
  s.route_world = longest->polyline;
  markers_[1].position_world = longest->polyline.empty() ? markers_[0].position_world : longest->polyline.back();
  s.markers = markers_;
  s.current_leg = {longest->polyline, 0.5f};
  s.glow = {true, markers_[1].position_world, 1.0f};
  const std::size_t rows = std::min<std::size_t>(kListRows, content_->names_en.size());
  s.list = {std::span<const std::string>(content_->names_en).first(rows), 0, list_title_};
  if (!longest->legs.empty()) s.subtitles = {longest->legs.front().text_en, longest->legs.front().text_ja};
  return s;
}

render::OverlayScene GuideScene::scene(const SceneInputs& in) {
  render::OverlayScene s;
  s.markers = std::span<const render::Marker>(markers_).first(1);
  const GuideStateMachine& m = *in.machine;
  if (m.state() == GuideState::kSelect || m.state() == GuideState::kConfirm) list_overlay(in, s);
  if (m.state() == GuideState::kExplain && m.destination() >= 0)
    route_overlay(content_->routes[static_cast<std::size_t>(m.destination())], in, s);
  return s;
}

}  // namespace kiosk::firmware
