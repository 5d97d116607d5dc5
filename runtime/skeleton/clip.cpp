// Clip frame access and resampling to another frame rate.
#include "skeleton/clip.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace kiosk {

PoseView Clip::pose(int frame) const {
  assert(frame >= 0 && frame < frame_count());
  const auto joints = static_cast<std::size_t>(skeleton.joint_count());
  const auto f = static_cast<std::size_t>(frame);
  return PoseView{root_positions[f], std::span<const Eigen::Quaternionf>(local_rotations).subspan(f * joints, joints)};
}

namespace {

// Number of output frames: the output rate is exactly target_fps, so the duration is kept to
// within half an output frame (exactly when the duration is a multiple of 1 / target_fps).
int resampled_count(const Clip& clip, double target_fps) {
  if (clip.frame_count() <= 1) return clip.frame_count();
  const double intervals = clip.duration_s() * target_fps;
  return static_cast<int>(std::llround(intervals)) + 1;
}

}  // namespace

Clip resample(const Clip& clip, double target_fps) {
  assert(target_fps > 0 && clip.fps > 0);
  Clip out;
  out.skeleton = clip.skeleton;
  out.fps = target_fps;
  const int count = resampled_count(clip, target_fps);
  const auto joints = static_cast<std::size_t>(clip.skeleton.joint_count());
  out.root_positions.reserve(static_cast<std::size_t>(count));
  out.local_rotations.reserve(static_cast<std::size_t>(count) * joints);
  const int last = clip.frame_count() - 1;
  for (int k = 0; k < count; ++k) {
    // Source position of output frame k, clamped so the last output frame never extrapolates.
    const double source = std::min(k * clip.fps / target_fps, static_cast<double>(last));
    const int i0 = std::min(static_cast<int>(std::floor(source)), last);
    const int i1 = std::min(i0 + 1, last);
    const auto w = static_cast<float>(source - i0);
    const auto f0 = static_cast<std::size_t>(i0);
    const auto f1 = static_cast<std::size_t>(i1);
    out.root_positions.push_back((1.0f - w) * clip.root_positions[f0] + w * clip.root_positions[f1]);
    for (std::size_t j = 0; j < joints; ++j) {
      const Eigen::Quaternionf& a = clip.local_rotations[f0 * joints + j];
      const Eigen::Quaternionf& b = clip.local_rotations[f1 * joints + j];
      out.local_rotations.push_back(a.slerp(w, b).normalized());  // Eigen takes the short arc
    }
  }
  return out;
}

}  // namespace kiosk
