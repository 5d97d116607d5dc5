#include "firmware/guide/guide_scene.hpp"

#include <algorithm>

namespace kiosk::firmware {

GuideScene::GuideScene(const Content& content) : content_(&content) {
  const Eigen::Vector3f here = content.routes.empty() ? Eigen::Vector3f::Zero() : content.routes.front().here_world;
  markers_.push_back({render::MarkerKind::kYouAreHere, here, "You are here"});
  markers_.push_back({render::MarkerKind::kDestination, Eigen::Vector3f::Zero(), ""});
  for (const std::string& name : content.names_en) {
    confirm_titles_.push_back("Did you say \"" + name + "\"?  select = yes, back = no");
    destination_title_.push_back("The way to " + name);
    for (int k = 0; k < 3; ++k) numbered_[k].push_back(std::to_string(k + 1) + "  " + name);
  }
  std::size_t longest = 0;
  for (const std::string& item : numbered_[2]) longest = std::max(longest, item.size());
  candidate_items_.resize(3);
  for (std::string& item : candidate_items_) item.reserve(longest + 1);
}

std::vector<std::string> GuideScene::strings() const {
  std::vector<std::string> all{list_title_, listening_title_, "You are here"};
  all.insert(all.end(), confirm_titles_.begin(), confirm_titles_.end());
  all.insert(all.end(), destination_title_.begin(), destination_title_.end());
  all.insert(all.end(), content_->names_en.begin(), content_->names_en.end());
  all.push_back(choose_title_);
  for (const auto& numbered : numbered_) all.insert(all.end(), numbered.begin(), numbered.end());
  for (const planner::RouteExplanation& r : content_->routes)
    for (const map::Leg& leg : r.legs) all.push_back(leg.text_en), all.push_back(leg.text_ja);
  return all;
}

void GuideScene::list_overlay(const SceneInputs& in, render::OverlayScene& s) {
  const GuideStateMachine& m = *in.machine;
  const int n = static_cast<int>(content_->names_en.size());
  const int rows = std::min(kListRows, n);
  const int first = std::clamp(m.highlighted() - rows / 2, 0, n - rows);
  s.list.items = std::span<const std::string>(content_->names_en)
                     .subspan(static_cast<std::size_t>(first), static_cast<std::size_t>(rows));
  s.list.highlighted = m.highlighted() - first;
  s.list.title = in.listening ? listening_title_ : list_title_;
  if (m.state() == GuideState::kConfirm && m.confirming() >= 0) {
    s.list.title = confirm_titles_[static_cast<std::size_t>(m.confirming())];
    const planner::RouteExplanation& r = content_->routes[static_cast<std::size_t>(m.confirming())];
    if (!r.polyline.empty()) s.route_world = r.polyline;
  }
  if (m.choosing()) candidate_overlay(m, s);
}

// Two or three heard candidates, numbered, the cursor on the one up/down reached.
void GuideScene::candidate_overlay(const GuideStateMachine& m, render::OverlayScene& s) {
  const int n = std::min(m.candidate_count(), 3);
  for (int i = 0; i < n; ++i)
    candidate_items_[std::size_t(i)] = numbered_[i][static_cast<std::size_t>(m.candidate(i))];  // within capacity
  s.list.items = std::span<const std::string>(candidate_items_).first(static_cast<std::size_t>(n));
  s.list.highlighted = m.candidate_cursor();
  s.list.title = choose_title_;
}

void GuideScene::route_overlay(const planner::RouteExplanation& route, const SceneInputs& in, render::OverlayScene& s) {
  s.route_world = route.polyline;
  markers_[1].position_world = route.to_marker_world;
  markers_[1].label = content_->names_en[route.to];
  s.markers = markers_;
  const planner::TickOutput& pose = *in.pose;
  const int n = static_cast<int>(route.legs.size());
  const int leg = std::min(in.trace->leg(), n - 1);
  if (!in.explaining || leg < 0) return;
  // The legs up to the current one, revealed as far as the finger has traced.
  s.current_leg = {in.trace->traced_polyline(route), in.trace->traced_share(route)};
  if (!in.voiced) s.subtitles = {route.legs[leg].text_en, route.legs[leg].text_ja};
  else if (in.spoken_leg >= 0 && in.spoken_leg < n) s.subtitles = {in.spoken_en, route.legs[in.spoken_leg].text_ja};
  s.glow = {pose.phase == planner::Phase::kTrace, pose.target_world_m,
            std::clamp(pose.correction_weight * 1.5f, 0.3f, 1.0f)};
}

render::OverlayScene GuideScene::everything() {
  render::OverlayScene s;
  const planner::RouteExplanation* longest = &content_->routes.front();
  for (const planner::RouteExplanation& r : content_->routes)
    if (r.legs.size() > longest->legs.size()) longest = &r;
  s.route_world = longest->polyline;
  markers_[1].position_world = longest->to_marker_world;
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
