#include "planner/pose_query.hpp"

#include <limits>

namespace kiosk::planner {

PoseQuery::PoseQuery(const motion::MotionDatabase& db, PoseQueryWeights weights) : db_(&db), weights_(weights) {
  auto state = db.explain_state();
  if (!state) return;
  for (std::uint32_t f : state->graph_frames)
    if (db.in_contact(f)) candidates_.push_back(f);
  contact_only_ = !candidates_.empty();
  if (!contact_only_) candidates_.assign(state->graph_frames.begin(), state->graph_frames.end());
}

float PoseQuery::cost(std::uint32_t frame, const Eigen::Vector3f& point_uvn, const Eigen::Vector3f& visitor_world) const {
  Eigen::Vector3f tip = motion::to_eigen(db_->fingertip_board_m()[frame]);
  Eigen::Vector3f person = motion::to_eigen(db_->visitor_root_world_m()[frame]);
  Eigen::Vector2f floor_gap(visitor_world.x() - person.x(), visitor_world.z() - person.z());
  return weights_.alpha * (point_uvn - tip).norm() + weights_.beta * floor_gap.norm();
}

std::uint32_t PoseQuery::find(const Eigen::Vector3f& point_uvn, const Eigen::Vector3f& visitor_world) const {
  std::uint32_t best = candidates_.empty() ? 0 : candidates_.front();
  float best_cost = std::numeric_limits<float>::infinity();
  for (std::uint32_t f : candidates_) {
    float c = cost(f, point_uvn, visitor_world);
    if (c < best_cost) {
      best_cost = c;
      best = f;
    }
  }
  return best;
}

}  // namespace kiosk::planner
