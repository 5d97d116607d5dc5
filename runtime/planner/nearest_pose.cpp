#include "planner/nearest_pose.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace kiosk::planner {

NearestPose::NearestPose(const motion::MotionDatabase& db, std::span<const std::uint32_t> frames) : db_(&db) {
  auto roots = db.guide_root_world_m();
  frames_.assign(frames.begin(), frames.end());
  std::stable_sort(frames_.begin(), frames_.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return roots[a].x < roots[b].x; });
  for (std::uint32_t f : frames_) x_.push_back(roots[f].x);
  if (!frames_.empty()) lowest_ = *std::min_element(frames_.begin(), frames_.end());
}

float NearestPose::distance(const motion::MotionDatabase& db, std::uint32_t a, std::uint32_t b) {
  auto roots = db.guide_root_world_m();
  auto tips = db.fingertip_board_m();
  return (motion::to_eigen(roots[a]) - motion::to_eigen(roots[b])).norm() +
         0.5f * (motion::to_eigen(tips[a]) - motion::to_eigen(tips[b])).norm();
}

// Outward from the query's x, the nearer side first; a frame's distance is at least its x gap.
std::uint32_t NearestPose::find(std::uint32_t frame) const {
  if (frames_.empty()) return 0;
  float qx = db_->guide_root_world_m()[frame].x;
  std::size_t hi = static_cast<std::size_t>(std::lower_bound(x_.begin(), x_.end(), qx) - x_.begin());
  std::size_t lo = hi;  // the lower side is [0, lo)
  float best = std::numeric_limits<float>::infinity();
  std::uint32_t best_frame = lowest_;  // a scan's, when nothing compares
  auto gap = [&](std::size_t i) { return std::abs(x_[i] - qx); };
  for (;;) {
    bool up = hi < x_.size() && gap(hi) <= best, down = lo > 0 && gap(lo - 1) <= best;
    if (!up && !down) break;
    std::size_t i = up && (!down || gap(hi) <= gap(lo - 1)) ? hi++ : --lo;
    float d = distance(*db_, frame, frames_[i]);
    if (d < best || (d == best && frames_[i] < best_frame)) {
      best = d;
      best_frame = frames_[i];
    }
  }
  return best_frame;
}

}  // namespace kiosk::planner
