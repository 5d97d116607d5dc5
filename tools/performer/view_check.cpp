#include "performer/view_check.hpp"

#include <algorithm>
#include <cmath>
#include <span>

namespace kiosk::performer {
namespace {

constexpr float kVisitorEyeM = 1.55f;  // planner::PlayerSettings::visitor_eye_height_m, as evaluate
constexpr float kTalkOffBoardM = 0.15f;

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(std::lround(q * double(v.size() - 1)))];
}

struct Touch {
  int first = 0, end = 0;  // [first, end) frames
};

std::vector<Touch> touches(const WorldTake& w, const std::string& explain) {
  std::vector<Touch> out;
  for (int f = 0; f < w.frames; ++f) {
    const bool on = w.contact[f] && w.states[f] == explain;
    if (on && (out.empty() || out.back().end != f)) out.push_back({f, f + 1});
    else if (on) out.back().end = f + 1;
  }
  return out;
}

}  // namespace

Result<CaptureView> CaptureView::make(const dataset::Dataset& d, const Skeleton& skeleton) {
  const auto elbow = skeleton.find(d.joint_for("right_elbow"));
  const Eigen::Vector2f lo(0, static_cast<float>(d.board.lower_edge_m));
  const Eigen::Vector2f hi(static_cast<float>(d.board.width_m),
                           static_cast<float>(d.board.lower_edge_m + d.board.height_m));
  auto view = eval::GuideView::make(skeleton, elbow ? *elbow : -1, lo, hi);
  if (!view) return view.error();
  return CaptureView(std::move(*view));
}

void CaptureView::add_touches(const WorldTake& w, const std::string& explain) {
  const std::vector<Touch> spans = touches(w, explain);
  if (spans.empty()) return;
  const std::size_t n = static_cast<std::size_t>(w.skeleton.joint_count());
  const Eigen::Vector3f here = w.at(spans.front().first, w.fingertip);
  Eigen::Vector3f destination = here;
  for (const Touch& t : spans) {
    const Eigen::Vector3f end = w.at(t.end - 1, w.fingertip);
    if ((end - here).head<2>().norm() > (destination - here).head<2>().norm()) destination = end;
  }
  const std::vector<Eigen::Vector3f> markers{here, destination};
  std::vector<Eigen::Vector3f> path;
  double sum = 0;
  long count = 0;
  for (const Touch& t : spans) {
    path.clear();
    for (int f = t.first; f < t.end; ++f) path.push_back(w.at(f, w.fingertip));
    if (path.size() < 2) continue;
    for (int f = t.first; f < t.end; ++f) {
      const std::size_t at = static_cast<std::size_t>(f) * n;
      view_.set_pose(std::span(w.positions).subspan(at, n), std::span(w.rotations).subspan(at, n));
      const double share = view_.route_occluded_share(path, markers);
      frame_occluded_.push_back(share);
      sum += share;
      ++count;
    }
  }
  if (count > 0) take_occluded_.push_back(sum / double(count));
}

void CaptureView::add_take(const dataset::Dataset& d, const WorldTake& w) {
  if (w.fingertip < 0 || w.rotations.size() != w.positions.size()) return;
  const std::string& explain = d.explain_state;
  add_touches(w, explain);
  const std::vector<Touch> spans = touches(w, explain);
  const int first_touch = spans.empty() ? w.frames : spans.front().first;
  const int last_touch = spans.empty() ? -1 : spans.back().end;
  const std::size_t n = static_cast<std::size_t>(w.skeleton.joint_count());
  for (int f = 0; f < w.frames; ++f) {
    const bool explaining = w.states[f] == explain;
    const bool greeting = w.states[f] == "greet";
    const bool talking = explaining && f > first_touch && f < last_touch && !w.contact[f] &&
                         std::abs(w.at(f, w.fingertip).z()) >= kTalkOffBoardM;
    if (!explaining && !greeting) continue;
    const std::size_t at = static_cast<std::size_t>(f) * n;
    view_.set_pose(std::span(w.positions).subspan(at, n), std::span(w.rotations).subspan(at, n));
    if (explaining) {
      ++explain_frames_;
      on_board_frames_ += view_.body_on_board() ? 1 : 0;
    }
    if ((!greeting && !talking) || w.visitor.empty()) continue;
    const Eigen::Vector3d& v = w.visitor[static_cast<std::size_t>(f)];
    const bool faces = view_.faces(Eigen::Vector3f(static_cast<float>(v.x()), kVisitorEyeM, static_cast<float>(v.z())));
    (greeting ? greet_frames_ : talk_frames_)++;
    if (faces) (greeting ? greet_facing_ : talk_facing_)++;
  }
}

nlohmann::json CaptureView::report() const {
  auto share = [](long a, long b) { return b > 0 ? double(a) / double(b) : 0.0; };
  return {{"route_occluded_share",
           {{"median", percentile(take_occluded_, 0.5)},
            {"p95", percentile(take_occluded_, 0.95)},
            {"max", percentile(take_occluded_, 1.0)},
            {"takes", take_occluded_.size()},
            {"frames", {{"median", percentile(frame_occluded_, 0.5)}, {"p95", percentile(frame_occluded_, 0.95)}}}}},
          {"facing_visitor_share",
           {{"all", share(greet_facing_ + talk_facing_, greet_frames_ + talk_frames_)},
            {"greet", share(greet_facing_, greet_frames_)},
            {"between_touches", share(talk_facing_, talk_frames_)},
            {"frames", greet_frames_ + talk_frames_}}},
          {"body_on_board_share", share(on_board_frames_, explain_frames_)}};
}

}  // namespace kiosk::performer
