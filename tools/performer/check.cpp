// The dataset check. Everything is measured on what was written and re-read, never on the
// performer's internal state.
#include "performer/check.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>

#include "dataset/same_skeleton.hpp"
#include "dataset/take.hpp"
#include "performer/joint_limits.hpp"
#include "performer/joint_speed.hpp"
#include "performer/view_check.hpp"

namespace kiosk::performer {
namespace {

// Planted-foot detection: near the floor (within 2 cm of the lowest the joint gets in the
// take) and moving slower than 0.1 m/s horizontally, for at least 0.2 s.
constexpr double kPlantedHeightM = 0.02;
constexpr double kPlantedSpeed = 0.10;
constexpr double kMinStanceS = 0.2;
constexpr double kStepMovedM = 0.05;  // a foot that moved this far between two instants stepped

struct Metrics {
  std::map<std::string, long> frames_by_state;
  double foot_slide_max_m = 0;
  std::string foot_slide_worst_at;  // "take:frame" of the largest slide
  long stances = 0;
  double contact_max_m = 0, contact_sum_m = 0;
  long contact_frames = 0;
  int far_targets = 0, far_target_steps = 0, far_without_step = 0, reaches = 0;
};

Result<WorldTake> to_world(const dataset::Dataset& d, int index, const dataset::TakeData& take) {
  const dataset::TakeData* loaded = &take;
  const Clip& clip = loaded->guide.clip;
  WorldTake w;
  w.name = d.takes[static_cast<std::size_t>(index)].name;
  w.skeleton = clip.skeleton;
  w.fps = clip.fps;
  w.frames = clip.frame_count();
  const int n = clip.skeleton.joint_count();
  if (auto tip = clip.skeleton.find(d.fingertip)) w.fingertip = *tip;
  else
    return make_error(d.takes[static_cast<std::size_t>(index)].guide_path + ": fingertip \"" + d.fingertip +
                      "\" (skeleton.fingertip of " + d.source + ") is not a joint");
  std::vector<Eigen::Vector3f> pos(static_cast<std::size_t>(n));
  std::vector<Eigen::Quaternionf> rot(static_cast<std::size_t>(n));
  w.positions.reserve(static_cast<std::size_t>(w.frames) * n);
  w.rotations.reserve(static_cast<std::size_t>(w.frames) * n);
  const Eigen::Quaternionf to_world_rotation(d.board.capture_to_world_rotation().cast<float>());
  for (int f = 0; f < w.frames; ++f) {
    local_to_model(clip.skeleton, clip.pose(f), pos, rot);
    for (const auto& p : pos) w.positions.push_back(d.board.capture_to_world(p.cast<double>()).cast<float>());
    for (const auto& q : rot) w.rotations.push_back((to_world_rotation * q).normalized());
  }
  w.states = dataset::labels_per_frame(loaded->annotation, d.state_track, d.fps, w.frames);
  const auto contact = dataset::labels_per_frame(loaded->annotation, d.contact_track, d.fps, w.frames);
  for (const auto& c : contact) w.contact.push_back(c == d.contact_label);
  for (int f = 0; f < w.frames && !loaded->visitor.empty(); ++f)
    w.visitor.push_back(d.board.capture_to_world(loaded->visitor.position_at(f / w.fps)));
  return w;
}

// Joint-limit pass: model-space FK again (rotations are needed, world positions suffice too but
// the rotations must be in one frame).
Status joint_limits(const dataset::Dataset& d, const std::string& take, JointLimitCheck*& check,
                    std::unique_ptr<JointLimitCheck>& owner, const Clip& clip) {
  if (!owner) {
    owner = std::make_unique<JointLimitCheck>(d, clip.skeleton);
    check = owner.get();
  }
  const int n = clip.skeleton.joint_count();
  std::vector<Eigen::Vector3f> pos(static_cast<std::size_t>(n));
  std::vector<Eigen::Quaternionf> rot(static_cast<std::size_t>(n));
  for (int f = 0; f < clip.frame_count(); ++f) {
    local_to_model(clip.skeleton, clip.pose(f), pos, rot);
    check->set_frame(take, f);
    check->add_frame(pos, rot);
  }
  return {};
}

void foot_slide(const WorldTake& w, const std::string& take, int joint, Metrics& m) {
  float lowest = 1e9f;
  for (int f = 0; f < w.frames; ++f) lowest = std::min(lowest, w.at(f, joint).y());
  const int min_frames = std::max(2, static_cast<int>(std::ceil(kMinStanceS * w.fps)));
  int start = -1;
  auto close_stance = [&](int end) {  // [start, end)
    if (start >= 0 && end - start >= min_frames) {
      ++m.stances;
      const Eigen::Vector3f a = w.at(start, joint);
      for (int f = start; f < end; ++f) {
        const Eigen::Vector3f b = w.at(f, joint);
        const double slide = std::hypot(b.x() - a.x(), b.z() - a.z());
        if (slide > m.foot_slide_max_m)
          m.foot_slide_max_m = slide, m.foot_slide_worst_at = take + ":" + std::to_string(f);
      }
    }
    start = -1;
  };
  for (int f = 0; f < w.frames; ++f) {
    const int f0 = std::max(0, f - 1), f1 = std::min(w.frames - 1, f + 1);
    const Eigen::Vector3f d = w.at(f1, joint) - w.at(f0, joint);
    const double speed = f1 > f0 ? std::hypot(d.x(), d.z()) * w.fps / (f1 - f0) : 0.0;
    const bool planted = w.at(f, joint).y() <= lowest + kPlantedHeightM && speed < kPlantedSpeed;
    if (planted && start < 0) start = f;
    if (!planted) close_stance(f);
  }
  close_stance(w.frames);
}

double arm_length(const Skeleton& s, int shoulder, int tip) {
  double len = 0;
  for (int j = tip; j != shoulder && j > 0; j = s.parents[j]) len += s.rest_offsets[j].norm();
  return len;
}

void contacts_and_reaches(const dataset::Dataset& d, const WorldTake& w, Metrics& m) {
  for (int f = 0; f < w.frames; ++f) {
    if (!w.contact[f]) continue;
    const double dist = std::abs(double(w.at(f, w.fingertip).z()));  // board plane is z = 0
    m.contact_max_m = std::max(m.contact_max_m, dist);
    m.contact_sum_m += dist;
    ++m.contact_frames;
  }
  const auto sh = w.skeleton.find(d.joint_for("right_shoulder"));
  const auto la = w.skeleton.find(d.joint_for("left_ankle"));
  const auto ra = w.skeleton.find(d.joint_for("right_ankle"));
  if (!sh || !la || !ra) return;
  const double comfortable = 0.8 * arm_length(w.skeleton, *sh, w.fingertip);
  int prev_end = 0;
  for (int f = 0; f < w.frames; ++f) {
    if (!w.contact[f] || (f > 0 && w.contact[f - 1])) {
      if (f > 0 && w.contact[f - 1] && !w.contact[f]) prev_end = f;
      continue;
    }
    // A contact starts at f: the approach (lift, steps, reach) began when the last contact
    // ended, at most 6 s ago (two side-step pairs and a reach take about 4 s).
    const int from = std::max(prev_end, f - static_cast<int>(6 * w.fps));
    ++m.reaches;
    const double dist = (w.at(f, w.fingertip) - w.at(from, *sh)).norm();
    if (dist <= comfortable) continue;
    ++m.far_targets;
    const bool stepped =
        (w.at(f, *la) - w.at(from, *la)).norm() > kStepMovedM || (w.at(f, *ra) - w.at(from, *ra)).norm() > kStepMovedM;
    (stepped ? m.far_target_steps : m.far_without_step)++;
  }
}

double round_to(double v, double step) { return std::round(v / step) * step; }

nlohmann::json report_of(const dataset::Dataset& d, const Metrics& m, const JointLimitCheck* limits,
                         const JointSpeedCheck& speeds, long frames_total) {
  nlohmann::json j;
  j["dataset"] = d.name;
  j["takes"] = d.takes.size();
  j["fps"] = d.fps;
  j["frames_total"] = frames_total;
  j["frames_by_state"] = nlohmann::json::object();
  for (const auto& s : d.states) j["frames_by_state"][s] = 0;
  for (const auto& [s, n] : m.frames_by_state) j["frames_by_state"][s.empty() ? "(none)" : s] = n;
  j["explain_frames"] = m.frames_by_state.count(d.explain_state) ? m.frames_by_state.at(d.explain_state) : 0;
  j["foot_slide_max_cm"] = round_to(m.foot_slide_max_m * 100, 0.001);
  j["foot_slide_worst_at"] = m.foot_slide_worst_at;
  j["stances"] = m.stances;
  j["joint_limit_violations"] = limits ? limits->violations() : 0;
  nlohmann::json lim = nlohmann::json::object();
  if (limits) {
    for (const auto& [name, s] : limits->stats())
      lim[name] = {{"max_deg", round_to(s.max_deg, 0.01)},
                   {"limit_deg", s.limit_deg},
                   {"violations", s.violations},
                   {"worst_at", s.worst_at}};
    j["joint_limits_skipped"] = limits->skipped();
  }
  j["joint_limits"] = lim;
  j["contact_frames"] = m.contact_frames;
  j["fingertip_board_contact_max_cm"] = round_to(m.contact_max_m * 100, 0.001);
  j["fingertip_board_contact_mean_cm"] =
      m.contact_frames ? round_to(m.contact_sum_m / m.contact_frames * 100, 0.001) : 0.0;
  j["reaches"] = m.reaches;
  j["far_targets"] = m.far_targets;
  j["far_target_steps"] = m.far_target_steps;
  j["far_targets_without_step"] = m.far_without_step;
  speeds.report(j);
  return j;
}

}  // namespace

Result<CheckResult> check_dataset(const std::string& path, const CheckOptions& options) {
  auto d = dataset::load_dataset(path, options.load);
  if (!d) return d.error();
  CheckResult result;
  result.dataset = *d;
  Metrics m;
  std::unique_ptr<JointLimitCheck> owner;
  JointLimitCheck* limits = nullptr;
  JointSpeedCheck speeds;
  long frames_total = 0;
  std::optional<capture::BvhClip> first_guide;
  std::optional<CaptureView> view;
  std::string view_error;
  const char* foot_roles[] = {"left_ankle", "right_ankle", "left_toe", "right_toe"};
  for (int i = 0; i < static_cast<int>(d->takes.size()); ++i) {
    auto loaded = dataset::load_take(*d, i);
    if (!loaded) return loaded.error();
    if (!first_guide) first_guide = loaded->guide;
    else if (Status s = dataset::same_skeleton(*first_guide, loaded->guide, loaded->take->guide_path); !s)
      return make_error(d->source + ": " + s.error().message);
    if (Status s = joint_limits(*d, d->takes[static_cast<std::size_t>(i)].name, limits, owner, loaded->guide.clip); !s)
      return s.error();
    speeds.set_take(d->takes[static_cast<std::size_t>(i)].name);
    speeds.add_clip(loaded->guide.clip);
    auto w = to_world(*d, i, *loaded);
    if (!w) return w.error();
    frames_total += w->frames;
    for (const auto& s : w->states) ++m.frames_by_state[s];
    for (const char* role : foot_roles)
      if (auto j = w->skeleton.find(d->joint_for(role)))
        foot_slide(*w, d->takes[static_cast<std::size_t>(i)].name, *j, m);
    contacts_and_reaches(*d, *w, m);
    if (!view && view_error.empty()) {
      auto made = CaptureView::make(*d, w->skeleton);
      if (made) view.emplace(std::move(*made));
      else view_error = made.error().message;
    }
    if (view) view->add_take(*d, *w);
    if (options.keep_takes) result.takes.push_back(std::move(*w));
  }
  result.report = report_of(*d, m, limits, speeds, frames_total);
  // A skeleton GuideView cannot measure (not a standing figure in metres) leaves the rest of the
  // check standing: the view section then names why.
  result.report["view"] = view ? view->report() : nlohmann::json{{"error", view_error}};
  return result;
}

}  // namespace kiosk::performer
