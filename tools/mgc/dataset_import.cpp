// Importing a capture session described by dataset.toml.
#include "mgc/dataset_import.hpp"

#include <algorithm>
#include <optional>

#include "dataset/same_skeleton.hpp"
#include "dataset/take.hpp"

namespace kiosk::mgc {

namespace {

std::string joint_list(const Skeleton& s) {
  std::string out;
  for (int i = 0; i < s.joint_count() && i < 40; ++i) out += (i ? ", " : "") + s.names[static_cast<std::size_t>(i)];
  return out;
}

// Labels -> state indices (-1 unlabelled) and contact flags for `frames` frames at kMotionFps.
void frame_labels(const dataset::Dataset& d, const capture::Annotation& a, int frames, TakeFrames& out) {
  const auto states = dataset::labels_per_frame(a, d.state_track, kMotionFps, frames);
  const auto contact = dataset::labels_per_frame(a, d.contact_track, kMotionFps, frames);
  out.state.resize(static_cast<std::size_t>(frames));
  out.contact.resize(static_cast<std::size_t>(frames));
  for (std::size_t f = 0; f < states.size(); ++f) {
    auto it = std::find(d.states.begin(), d.states.end(), states[f]);
    out.state[f] = it == d.states.end() ? -1 : static_cast<int>(it - d.states.begin());
    out.contact[f] = contact[f] == d.contact_label ? 1 : 0;
  }
}

}  // namespace

Result<MotionSet> import_dataset(const dataset::Dataset& d) {
  MotionSet set;
  set.fps = kMotionFps;
  set.state_names = d.states;
  auto explain = std::find(d.states.begin(), d.states.end(), d.explain_state);
  set.explain_state = explain == d.states.end() ? -1 : static_cast<int>(explain - d.states.begin());
  set.board_width_m = static_cast<float>(d.board.width_m);
  set.board_height_m = static_cast<float>(d.board.height_m);
  set.board_lower_edge_m = static_cast<float>(d.board.lower_edge_m);
  set.left_hip_joint = d.joint_for("left_hip");
  set.right_hip_joint = d.joint_for("right_hip");
  if (d.takes.empty()) return make_error(d.source + ": no takes");
  const Eigen::Matrix3d rotation = d.board.capture_to_world_rotation();
  const Eigen::Vector3d translation = d.board.capture_to_world(Eigen::Vector3d::Zero());
  std::optional<capture::BvhClip> first;
  for (int t = 0; t < static_cast<int>(d.takes.size()); ++t) {
    auto take = dataset::load_take(d, t);
    if (!take) return take.error();
    if (!first) first = take->guide;
    else if (Status s = dataset::same_skeleton(*first, take->guide, take->take->guide_path); !s)
      return make_error(d.source + ": " + s.error().message);
    const Clip& source = take->guide.clip;
    auto tip = source.skeleton.find(d.fingertip);
    if (!tip)
      return make_error(d.source + ": fingertip \"" + d.fingertip + "\" is not a joint of " + take->take->guide_path +
                        " (joints: " + joint_list(source.skeleton) + ")");
    const Clip world =
        transform_clip(source.fps == kMotionFps ? source : resample(source, kMotionFps), rotation, translation);
    TakeFrames frames;
    frames.name = take->take->name;
    frames.clip = &world;
    frame_labels(d, take->annotation, world.frame_count(), frames);
    if (!take->visitor.empty())
      for (int f = 0; f < world.frame_count(); ++f)
        frames.visitor_world_m.push_back(
            (rotation * take->visitor.position_at(f / kMotionFps) + translation).cast<float>());
    if (Status s = append_take(set, frames); !s) return make_error(d.source + ": " + s.error().message);
    set.fingertip_joint = *tip;
    set.source_takes.push_back(take->take->name + ": " + take->take->guide_path);
  }
  return set;
}

Result<MotionSet> import_dataset_file(const std::string& path) {
  auto d = dataset::load_dataset(path);
  if (!d) return d.error();
  return import_dataset(*d);
}

}  // namespace kiosk::mgc
