#include "performer/joint_speed.hpp"

#include <algorithm>
#include <cmath>

namespace kiosk::performer {

double joint_speed_rad_s(const Clip& clip, int frame, int joint) {
  const int n = clip.skeleton.joint_count();
  const auto& a = clip.local_rotations[static_cast<std::size_t>(frame) * n + joint];
  const auto& b = clip.local_rotations[static_cast<std::size_t>(frame + 1) * n + joint];
  const Eigen::Quaterniond d = (b.cast<double>() * a.cast<double>().conjugate()).normalized();
  // |w| picks the short way round (q and −q are the same rotation).
  const double angle = 2 * std::atan2(d.vec().norm(), std::abs(d.w()));
  return angle * clip.fps;
}

void JointSpeedCheck::add_clip(const Clip& clip) {
  const Skeleton& s = clip.skeleton;
  for (int j = 0; j < s.joint_count(); ++j) {
    if (s.is_end_site[j]) continue;
    auto& v = samples_[s.names[j]];
    for (int f = 0; f + 1 < clip.frame_count(); ++f) {
      const double w = joint_speed_rad_s(clip, f, j);
      v.push_back(static_cast<float>(w));
      if (w > max_overall_) {
        max_overall_ = w;
        worst_at_ = s.names[j] + " " + take_ + ":" + std::to_string(f);
      }
    }
  }
}

namespace {

double round_to(double v, double step) { return std::round(v / step) * step; }

// Nearest-rank percentile.
double percentile(std::vector<float> v, double p) {
  if (v.empty()) return 0;
  const std::size_t k = std::min(v.size() - 1, static_cast<std::size_t>(std::ceil(p * v.size())) - 1);
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

}  // namespace

void JointSpeedCheck::report(nlohmann::json& out) const {
  nlohmann::json p99 = nlohmann::json::object(), mx = nlohmann::json::object();
  for (const auto& [name, v] : samples_) {
    p99[name] = round_to(percentile(v, 0.99), 0.001);
    mx[name] = round_to(v.empty() ? 0.0 : double(*std::max_element(v.begin(), v.end())), 0.001);
  }
  out["joint_speed_p99_rad_s"] = p99;
  out["joint_speed_max_rad_s"] = mx;
  out["joint_speed_max_overall_rad_s"] = round_to(max_overall_, 0.001);
  out["joint_speed_worst_at"] = worst_at_;
}

}  // namespace kiosk::performer
