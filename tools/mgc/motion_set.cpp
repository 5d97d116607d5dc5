// Building a MotionSet from world-frame takes.
#include "mgc/motion_set.hpp"

#include <cassert>

namespace kiosk::mgc {

PoseView MotionSet::pose(std::uint32_t frame) const {
  const auto j = static_cast<std::size_t>(joint_count());
  return PoseView{root_world_m[frame], std::span<const Eigen::Quaternionf>(local_rotations).subspan(frame * j, j)};
}

namespace {

// The set keeps one skeleton and every take's local rotations: joint names and parents must
// be the first take's. (Bones are compared where the takes are read, where it is known which
// joints have position channels: dataset::same_skeleton.)
Status same_joints(const Skeleton& a, const Skeleton& b, const std::string& take) {
  if (a.names != b.names || a.parents != b.parents)
    return make_error("take " + take + ": its skeleton (" + std::to_string(b.joint_count()) +
                      " joints) differs from the first take's (" + std::to_string(a.joint_count()) +
                      " joints): takes must share one skeleton");
  return {};
}

}  // namespace

Status append_take(MotionSet& set, const TakeFrames& take) {
  const Clip& clip = *take.clip;
  if (Status s = clip.skeleton.validate(); !s) return make_error("take " + take.name + ": " + s.error().message);
  if (set.skeleton.joint_count() == 0) {
    set.skeleton = clip.skeleton;
  } else if (Status s = same_joints(set.skeleton, clip.skeleton, take.name); !s) {
    return s;
  }
  const int frames = clip.frame_count();
  if (static_cast<int>(take.state.size()) != frames)
    return make_error("take " + take.name + ": state labels do not cover its frames");
  const auto joints = static_cast<std::size_t>(clip.skeleton.joint_count());
  Run* run = nullptr;
  for (int f = 0; f < frames; ++f) {
    const auto u = static_cast<std::size_t>(f);
    const int state = take.state[u];
    if (state < 0) {
      ++set.dropped_unlabelled_frames;
      run = nullptr;
      continue;
    }
    if (!run || run->state != state) {
      set.runs.push_back(Run{take.name, set.frame_count(), 0, static_cast<std::uint32_t>(f), state});
      run = &set.runs.back();
    }
    ++run->frame_count;
    set.root_world_m.push_back(clip.root_positions[u]);
    const auto pose = clip.local_rotations.begin() + static_cast<std::ptrdiff_t>(u * joints);
    set.local_rotations.insert(set.local_rotations.end(), pose, pose + static_cast<std::ptrdiff_t>(joints));
    set.visitor_world_m.push_back(take.visitor_world_m.empty() ? Eigen::Vector3f::Zero() : take.visitor_world_m[u]);
    set.state.push_back(static_cast<std::uint8_t>(state));
    set.contact.push_back(take.contact.empty() ? 0 : take.contact[u]);
  }
  return {};
}

Clip transform_clip(const Clip& clip, const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation_m) {
  Clip out = clip;
  const Eigen::Quaternionf q(rotation.cast<float>());
  const auto joints = static_cast<std::size_t>(clip.skeleton.joint_count());
  for (std::size_t f = 0; f < clip.root_positions.size(); ++f) {
    out.root_positions[f] = (rotation * clip.root_positions[f].cast<double>() + translation_m).cast<float>();
    out.local_rotations[f * joints] = (q * clip.local_rotations[f * joints]).normalized();
  }
  return out;
}

}  // namespace kiosk::mgc
