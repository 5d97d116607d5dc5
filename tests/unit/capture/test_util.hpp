// Helpers shared by the capture tests: FK of a clip frame and the largest joint distance.
#pragma once

#include <algorithm>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "skeleton/clip.hpp"

namespace kiosk::capture::test {

inline std::vector<Eigen::Vector3f> model_positions(const Clip& clip, int frame) {
  const auto n = static_cast<std::size_t>(clip.skeleton.joint_count());
  std::vector<Eigen::Vector3f> positions(n);
  std::vector<Eigen::Quaternionf> rotations(n);
  local_to_model(clip.skeleton, clip.pose(frame), positions, rotations);
  return positions;
}

// Largest distance between the joints of the same name (end sites named by their parent, as
// the reader names them) of two clips over all frames, in metres; infinite when a joint of `a`
// has no match in `b` or the frame counts differ.
inline float max_joint_distance(const Clip& a, const Clip& b) {
  if (a.frame_count() != b.frame_count()) return std::numeric_limits<float>::infinity();
  std::vector<int> match;
  for (int j = 0; j < a.skeleton.joint_count(); ++j) {
    const auto u = static_cast<std::size_t>(j);
    const std::string name = a.skeleton.is_end_site[u]
                                 ? a.skeleton.names[static_cast<std::size_t>(a.skeleton.parents[u])] + "_end"
                                 : a.skeleton.names[u];
    const std::optional<int> k = b.skeleton.find(name);
    if (!k) return std::numeric_limits<float>::infinity();
    match.push_back(*k);
  }
  float worst = 0;
  for (int f = 0; f < a.frame_count(); ++f) {
    const auto pa = model_positions(a, f);
    const auto pb = model_positions(b, f);
    for (std::size_t j = 0; j < pa.size(); ++j) {
      worst = std::max(worst, (pa[j] - pb[static_cast<std::size_t>(match[j])]).norm());
    }
  }
  return worst;
}

}  // namespace kiosk::capture::test
