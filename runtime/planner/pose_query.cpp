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
  for (std::uint32_t f : candidates_) {
    Eigen::Vector3f tip = motion::to_eigen(db.fingertip_board_m()[f]);
    Eigen::Vector3f person = motion::to_eigen(db.visitor_root_world_m()[f]);
    tip_u_.push_back(tip.x());
    tip_v_.push_back(tip.y());
    tip_n_.push_back(tip.z());
    person_x_.push_back(person.x());
    person_z_.push_back(person.z());
  }
}

float PoseQuery::cost(std::uint32_t frame, const Eigen::Vector3f& point_uvn, const Eigen::Vector3f& visitor_world) const {
  Eigen::Vector3f person = motion::to_eigen(db_->visitor_root_world_m()[frame]);
  return eq1_cost(motion::to_eigen(db_->fingertip_board_m()[frame]), {person.x(), person.z()}, point_uvn, visitor_world);
}

float PoseQuery::eq1_cost(const Eigen::Vector3f& tip_uvn, const Eigen::Vector2f& person_xz, const Eigen::Vector3f& point_uvn,
                          const Eigen::Vector3f& visitor_world) const {
  Eigen::Vector2f floor_gap(visitor_world.x() - person_xz.x(), visitor_world.z() - person_xz.y());
  return weights_.alpha * (point_uvn - tip_uvn).norm() + weights_.beta * floor_gap.norm();
}

// cost() over the packed candidates.
std::uint32_t PoseQuery::find(const Eigen::Vector3f& point_uvn, const Eigen::Vector3f& visitor_world) const {
  std::size_t best = 0;
  float best_cost = std::numeric_limits<float>::infinity();
  for (std::size_t i = 0; i < candidates_.size(); ++i) {
    float c = eq1_cost({tip_u_[i], tip_v_[i], tip_n_[i]}, {person_x_[i], person_z_[i]}, point_uvn, visitor_world);
    if (c < best_cost) {
      best_cost = c;
      best = i;
    }
  }
  return candidates_.empty() ? 0 : candidates_[best];
}

}  // namespace kiosk::planner
