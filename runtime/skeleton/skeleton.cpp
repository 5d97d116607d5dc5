// Skeleton queries, validation and forward kinematics (local -> model space).
#include "skeleton/skeleton.hpp"

#include <cassert>
#include <string>
#include <unordered_set>

namespace kiosk {

std::optional<int> Skeleton::find(std::string_view name) const {
  for (int i = 0; i < joint_count(); ++i) {
    if (names[static_cast<std::size_t>(i)] == name) return i;
  }
  return std::nullopt;
}

namespace {

Error joint_error(const Skeleton& s, int joint, const std::string& what) {
  return make_error("skeleton: joint " + std::to_string(joint) + " '" + s.names[static_cast<std::size_t>(joint)] +
                    "': " + what);
}

Status check_sizes(const Skeleton& s) {
  const std::size_t n = s.names.size();
  if (n == 0) return make_error("skeleton: no joints");
  if (s.parents.size() != n || s.rest_offsets.size() != n || s.is_end_site.size() != n) {
    return make_error("skeleton: sizes disagree: " + std::to_string(n) + " names, " + std::to_string(s.parents.size()) +
                      " parents, " + std::to_string(s.rest_offsets.size()) + " rest offsets, " +
                      std::to_string(s.is_end_site.size()) + " end-site flags");
  }
  return {};
}

}  // namespace

Status Skeleton::validate() const {
  if (Status sizes = check_sizes(*this); !sizes) return sizes;
  if (parents[0] != -1) return joint_error(*this, 0, "the root must have parent -1");
  std::unordered_set<std::string_view> seen;
  for (int i = 0; i < joint_count(); ++i) {
    const auto u = static_cast<std::size_t>(i);
    if (names[u].empty()) return make_error("skeleton: joint " + std::to_string(i) + ": empty name");
    if (!seen.insert(names[u]).second) return joint_error(*this, i, "duplicate name");
    if (!rest_offsets[u].allFinite()) return joint_error(*this, i, "rest offset is not finite");
    if (i == 0) continue;
    const int p = parents[u];
    if (p < 0 || p >= i) {
      return joint_error(*this, i, "parent " + std::to_string(p) + " does not precede it");
    }
    if (is_end_site[static_cast<std::size_t>(p)]) {
      return joint_error(*this, i, "its parent is an end site");
    }
  }
  return {};
}

// Parents precede children, so one forward pass suffices. The root's model transform is the
// pose's root position and rotation (its rest offset is already part of root_position); every
// other joint sits at its rest offset in its parent's frame.
void local_to_model(const Skeleton& skeleton, const PoseView& pose, std::span<Eigen::Vector3f> out_positions,
                    std::span<Eigen::Quaternionf> out_rotations) {
  const auto n = static_cast<std::size_t>(skeleton.joint_count());
  assert(pose.local_rotations.size() >= n);
  assert(out_positions.size() >= n && out_rotations.size() >= n);
  if (n == 0) return;
  out_positions[0] = pose.root_position;
  out_rotations[0] = pose.local_rotations[0];
  for (std::size_t i = 1; i < n; ++i) {
    const auto p = static_cast<std::size_t>(skeleton.parents[i]);
    out_positions[i] = out_positions[p] + out_rotations[p] * skeleton.rest_offsets[i];
    out_rotations[i] = out_rotations[p] * pose.local_rotations[i];
  }
}

}  // namespace kiosk
