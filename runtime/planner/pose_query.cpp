#include "planner/pose_query.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace kiosk::planner {

namespace {
constexpr float kCellM = 0.05f;  // about the spread of a hand's dwell on the board
constexpr int kMaxCells = 256;   // per side; a wider spread gets wider cells
}  // namespace

PoseQuery::PoseQuery(const motion::MotionDatabase& db, PoseQueryWeights weights) : db_(&db), weights_(weights) {
  auto state = db.explain_state();
  if (!state) return;
  for (std::uint32_t f : state->graph_frames)
    if (db.in_contact(f)) candidates_.push_back(f);
  contact_only_ = !candidates_.empty();
  if (!contact_only_) candidates_.assign(state->graph_frames.begin(), state->graph_frames.end());
  build_grid();
}

namespace {
// The cell along one axis that holds `value` (the nearest cell for one outside the grid).
int cell_along(float value, float origin, float cell_m, int count) {
  float i = (value - origin) / cell_m;
  return std::isfinite(i) ? static_cast<int>(std::clamp(i, 0.0f, static_cast<float>(count - 1))) : 0;
}
}  // namespace

int PoseQuery::column(float u) const { return cell_along(u, u0_, cell_m_, columns_); }
int PoseQuery::row(float v) const { return cell_along(v, v0_, cell_m_, rows_); }

// The candidates sorted by cell (a counting sort), each cell's in ascending frame order.
void PoseQuery::build_grid() {
  if (candidates_.empty()) return;
  auto tips = db_->fingertip_board_m();
  float u1 = tips[candidates_[0]].x, v1 = tips[candidates_[0]].y;
  u0_ = u1;
  v0_ = v1;
  for (std::uint32_t f : candidates_) {
    u0_ = std::min(u0_, tips[f].x), u1 = std::max(u1, tips[f].x);
    v0_ = std::min(v0_, tips[f].y), v1 = std::max(v1, tips[f].y);
  }
  cell_m_ = std::max({kCellM, (u1 - u0_) / kMaxCells, (v1 - v0_) / kMaxCells});
  columns_ = std::min(kMaxCells, static_cast<int>((u1 - u0_) / cell_m_) + 1);
  rows_ = std::min(kMaxCells, static_cast<int>((v1 - v0_) / cell_m_) + 1);
  auto cell_of = [&](std::uint32_t f) {
    return static_cast<std::size_t>(row(tips[f].y)) * columns_ + column(tips[f].x);
  };
  cell_begin_.assign(static_cast<std::size_t>(columns_) * rows_ + 1, 0);
  for (std::uint32_t f : candidates_) ++cell_begin_[cell_of(f) + 1];
  for (std::size_t c = 1; c < cell_begin_.size(); ++c) cell_begin_[c] += cell_begin_[c - 1];
  std::vector<std::uint32_t> fill(cell_begin_.begin(), cell_begin_.end() - 1);
  frame_.resize(candidates_.size());
  for (std::uint32_t f : candidates_) frame_[fill[cell_of(f)]++] = f;
  for (std::uint32_t f : frame_) {
    Eigen::Vector3f person = motion::to_eigen(db_->visitor_root_world_m()[f]);
    tip_u_.push_back(tips[f].x);
    tip_v_.push_back(tips[f].y);
    tip_n_.push_back(tips[f].z);
    person_x_.push_back(person.x());
    person_z_.push_back(person.z());
  }
}

float PoseQuery::cost(std::uint32_t frame, const Eigen::Vector3f& point_uvn,
                      const Eigen::Vector3f& visitor_world) const {
  Eigen::Vector3f person = motion::to_eigen(db_->visitor_root_world_m()[frame]);
  return eq1_cost(motion::to_eigen(db_->fingertip_board_m()[frame]), {person.x(), person.z()}, point_uvn,
                  visitor_world);
}

float PoseQuery::eq1_cost(const Eigen::Vector3f& tip_uvn, const Eigen::Vector2f& person_xz,
                          const Eigen::Vector3f& point_uvn, const Eigen::Vector3f& visitor_world) const {
  Eigen::Vector2f floor_gap(visitor_world.x() - person_xz.x(), visitor_world.z() - person_xz.y());
  return weights_.alpha * (point_uvn - tip_uvn).norm() + weights_.beta * floor_gap.norm();
}

// cost() over one cell's candidates, unless the cell is too far from the point to hold a better one.
void PoseQuery::scan_cell(int x, int y, const Eigen::Vector3f& point_uvn, const Eigen::Vector3f& visitor_world,
                          Best& best) const {
  float cell_u = u0_ + static_cast<float>(x) * cell_m_, cell_v = v0_ + static_cast<float>(y) * cell_m_;
  float du = std::max({0.0f, cell_u - point_uvn.x(), point_uvn.x() - (cell_u + cell_m_)});
  float dv = std::max({0.0f, cell_v - point_uvn.y(), point_uvn.y() - (cell_v + cell_m_)});
  if (weights_.alpha * std::sqrt(du * du + dv * dv) > best.cost) return;
  std::size_t cell = static_cast<std::size_t>(y) * columns_ + x;
  for (std::uint32_t i = cell_begin_[cell]; i < cell_begin_[cell + 1]; ++i) {
    float c = eq1_cost({tip_u_[i], tip_v_[i], tip_n_[i]}, {person_x_[i], person_z_[i]}, point_uvn, visitor_world);
    if (c < best.cost || (c == best.cost && frame_[i] < best.frame)) best = Best{c, frame_[i]};
  }
}

// The cells in rings around the point's: every cell of ring r is at least (r − 1) cells from
// the point, and the fingertip term alone costs α per metre of that.
std::uint32_t PoseQuery::find(const Eigen::Vector3f& point_uvn, const Eigen::Vector3f& visitor_world) const {
  if (candidates_.empty()) return 0;
  Best best{std::numeric_limits<float>::infinity(), std::numeric_limits<std::uint32_t>::max()};
  int cx = column(point_uvn.x()), cy = row(point_uvn.y());
  for (int r = 0; r <= std::max(columns_, rows_); ++r) {
    if (weights_.alpha * static_cast<float>(r - 1) * cell_m_ > best.cost) break;
    for (int y = std::max(0, cy - r); y <= std::min(rows_ - 1, cy + r); ++y) {
      bool edge_row = y == cy - r || y == cy + r;
      for (int x = cx - r; x <= cx + r; x += edge_row ? 1 : 2 * std::max(r, 1))
        if (x >= 0 && x < columns_) scan_cell(x, y, point_uvn, visitor_world, best);
    }
  }
  // NaN in the point or the visitor makes every cost NaN: the first candidate then.
  return best.frame == std::numeric_limits<std::uint32_t>::max() ? candidates_.front() : best.frame;
}

}  // namespace kiosk::planner
