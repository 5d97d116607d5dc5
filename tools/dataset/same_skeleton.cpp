#include "dataset/same_skeleton.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace kiosk::dataset {
namespace {

bool has_position_channels(const capture::BvhInfo& info, std::size_t joint) {
  return joint < info.channels.size() && info.channels[joint].find("position") != std::string::npos;
}

std::string millimetres(double m) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f mm", m * 1000);
  return text;
}

}  // namespace

Status same_skeleton(const capture::BvhClip& first, const capture::BvhClip& other, const std::string& take) {
  const Skeleton& a = first.clip.skeleton;
  const Skeleton& b = other.clip.skeleton;
  if (a.names != b.names || a.parents != b.parents)
    return make_error(take + ": its skeleton (" + std::to_string(b.joint_count()) +
                      " joints) differs from the first take's (" + std::to_string(a.joint_count()) +
                      " joints) in its joint names or parents: takes must share one skeleton");
  for (std::size_t j = 1; j < a.names.size(); ++j) {
    if (has_position_channels(first.info, j) || has_position_channels(other.info, j)) continue;
    const double la = a.rest_offsets[j].norm(), lb = b.rest_offsets[j].norm();
    // An end site of zero length marks the chain's end at the joint and says nothing of the
    // bone (14 of the 15 Bandai-Namco guide clips; the 15th gives the head and hands theirs).
    if (a.is_end_site[j] && (la == 0.0 || lb == 0.0)) continue;
    const double tolerance = std::max(kBoneLengthToleranceM, kBoneLengthToleranceShare * std::max(la, lb));
    if (std::abs(la - lb) > tolerance)
      return make_error(take + ": the bone to joint " + a.names[j] + " is " + millimetres(lb) + " long, " +
                        millimetres(la) + " in the first take: takes must share one skeleton");
  }
  return {};
}

}  // namespace kiosk::dataset
