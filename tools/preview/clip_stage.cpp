#include "clip_stage.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>

#include "capture/bvh.hpp"

namespace kiosk::preview {
namespace {

float figure_height(const Clip& clip) {
  const int n = clip.skeleton.joint_count();
  std::vector<Eigen::Vector3f> p(n);
  std::vector<Eigen::Quaternionf> r(n);
  local_to_model(clip.skeleton, clip.pose(0), p, r);
  float lo = p[0].y(), hi = lo;
  for (const auto& q : p) lo = std::min(lo, q.y()), hi = std::max(hi, q.y());
  return hi - lo;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// The right index fingertip if there is one, else the right hand's end site, else any end
// site under a right hand.
int find_fingertip(const Skeleton& s) {
  int best = -1, best_rank = 0;
  for (int j = 0; j < s.joint_count(); ++j) {
    if (!s.is_end_site[j]) continue;
    const std::string parent = lower(s.names[s.parents[j]]);
    const bool right = parent.find("right") != std::string::npos || parent.ends_with("_r") || parent.starts_with("r");
    if (!right) continue;
    const int rank = parent.find("index") != std::string::npos    ? 3
                     : parent.find("finger") != std::string::npos ? 2
                     : parent.find("hand") != std::string::npos   ? 1
                                                                  : 0;
    if (rank > best_rank) best = j, best_rank = rank;
  }
  return best;
}

}  // namespace

Result<StagedClip> stage_bvh(const std::string& path, const StageOptions& options) {
  StagedClip out;
  double scale = options.scale;
  if (scale <= 0) {
    auto probe = capture::read_bvh(path);
    if (!probe) return probe.error();
    if (probe->clip.frame_count() == 0) return make_error(path + ": no frames");
    const float h = figure_height(probe->clip);
    if (h > 50) {
      scale = 0.01, out.scale_reason = "figure is " + std::to_string(h) + " units tall: centimetres";
    } else if (h > 2.5f) {
      scale = 1.70 / h, out.scale_reason = "figure is " + std::to_string(h) + " units tall: scaled to 1.70 m";
    } else {
      scale = 1.0, out.scale_reason = "figure is " + std::to_string(h) + " units tall: metres";
    }
  } else {
    out.scale_reason = "given";
  }
  capture::BvhReadOptions read;
  read.scale = scale;
  auto bvh = capture::read_bvh(path, read);
  if (!bvh) return bvh.error();
  out.clip = std::move(bvh->clip);
  out.scale_used = scale;
  if (out.clip.frame_count() == 0) return make_error(path + ": no frames");
  const int n = out.clip.skeleton.joint_count();
  out.bind_positions.resize(n);
  out.bind_rotations.resize(n);
  PoseView first = out.clip.pose(0);
  first.root_position = Eigen::Vector3f(0, first.root_position.y(), 0);
  local_to_model(out.clip.skeleton, first, out.bind_positions, out.bind_rotations);
  out.fingertip = find_fingertip(out.clip.skeleton);
  return out;
}

void pose_in_world(const StagedClip& staged, const StageOptions& options, int frame,
                   std::vector<Eigen::Vector3f>& positions, std::vector<Eigen::Quaternionf>& rotations) {
  const Clip& clip = staged.clip;
  local_to_model(clip.skeleton, clip.pose(frame), positions, rotations);
  const Eigen::Vector3f origin(clip.root_positions[0].x(), 0, clip.root_positions[0].z());
  const Eigen::Quaternionf yaw(
      Eigen::AngleAxisf(options.yaw_deg * std::numbers::pi_v<float> / 180.0f, Eigen::Vector3f::UnitY()));
  const Eigen::Vector3f at(options.at_xz.x(), 0, options.at_xz.y());
  for (std::size_t j = 0; j < positions.size(); ++j) {
    positions[j] = yaw * (positions[j] - origin) + at;
    rotations[j] = yaw * rotations[j];
  }
}

}  // namespace kiosk::preview
