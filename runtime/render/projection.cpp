#include "render/projection.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <string>

namespace kiosk::render {
namespace {

const char* kCornerNames[4] = {"lower-left", "lower-right", "upper-right", "upper-left"};

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

std::string corner(int i) { return std::to_string(i) + " (" + kCornerNames[i] + ")"; }

Status check_corner_quad(const std::array<Eigen::Vector2d, 4>& p) {
  for (int i = 0; i < 4; ++i) {
    if (!p[i].allFinite()) return make_error("calibration: board corner " + corner(i) + " is not a finite number");
    for (int j = i + 1; j < 4; ++j)
      if ((p[i] - p[j]).norm() < 1.0)
        return make_error("calibration: board corners " + corner(i) + " and " + corner(j) + " fall on the same pixel");
  }
  // Every triple of corners must span a triangle (no three on a line) ...
  for (int skip = 0; skip < 4; ++skip) {
    int t[3], n = 0;
    for (int i = 0; i < 4; ++i)
      if (i != skip) t[n++] = i;
    const double area2 = std::abs(cross2(p[t[1]] - p[t[0]], p[t[2]] - p[t[0]]));
    const double scale = std::max({(p[t[1]] - p[t[0]]).norm(), (p[t[2]] - p[t[0]]).norm(), 1.0});
    if (area2 < 1e-3 * scale * scale)
      return make_error("calibration: board corners " + corner(t[0]) + ", " + corner(t[1]) + " and " + corner(t[2]) +
                        " lie on one line (degenerate)");
  }
  // ... and the quad must be convex with the corners in order around it.
  double sign = 0;
  for (int i = 0; i < 4; ++i) {
    const double turn = cross2(p[(i + 1) % 4] - p[i], p[(i + 2) % 4] - p[(i + 1) % 4]);
    if (sign == 0) sign = turn;
    if (turn * sign <= 0)
      return make_error(
          "calibration: board corners do not form a convex quad in the order "
          "lower-left, lower-right, upper-right, upper-left (check corner " +
          corner((i + 1) % 4) + ")");
  }
  return {};
}

}  // namespace

std::array<Eigen::Vector2d, 4> BoardGeometry::corners_wall_m() const {
  const Eigen::Vector2d& o = lower_left_wall_m;
  return {o, o + Eigen::Vector2d(width_m, 0), o + Eigen::Vector2d(width_m, height_m), o + Eigen::Vector2d(0, height_m)};
}

Eigen::Vector2d Homography::to_px(const Eigen::Vector2d& wall_m) const {
  return (wall_to_px * wall_m.homogeneous()).hnormalized();
}

Eigen::Vector2d Homography::to_wall(const Eigen::Vector2d& px) const {
  return (wall_to_px.inverse() * px.homogeneous()).hnormalized();
}

glm::mat4 Homography::wall_to_clip(int width_px, int height_px, float depth_scale) const {
  Eigen::Matrix3d to_ndc;
  to_ndc << 2.0 / width_px, 0, -1, 0, -2.0 / height_px, 1, 0, 0, 1;
  const Eigen::Matrix3d h = to_ndc * wall_to_px;
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  for (int r : {0, 1}) {
    m(r, 0) = h(r, 0);
    m(r, 1) = h(r, 1);
    m(r, 3) = h(r, 2);
  }
  m(2, 2) = -depth_scale;
  m(3, 0) = h(2, 0);
  m(3, 1) = h(2, 1);
  m(3, 3) = h(2, 2);
  glm::mat4 out;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) out[c][r] = static_cast<float>(m(r, c));
  return out;
}

bool Homography::mirrored() const {
  // The Jacobian determinant of a homography is det(H) / w^3, so where w > 0 its sign is the
  // sign of det(H). Wall is y-up, pixels y-down: an unmirrored warp has det(H) < 0.
  return wall_to_px.determinant() > 0;
}

Result<Homography> solve_board_homography(const BoardGeometry& board, const ProjectorCalibration& calibration) {
  if (calibration.width_px <= 0 || calibration.height_px <= 0)
    return make_error("calibration: projector image size " + std::to_string(calibration.width_px) + "x" +
                      std::to_string(calibration.height_px) + " is not positive");
  if (!(board.width_m > 0 && board.height_m > 0) || !board.lower_left_wall_m.allFinite())
    return make_error("calibration: board size must be positive and finite");
  if (Status s = check_corner_quad(calibration.board_corners_px); !s) return s.error();
  const auto wall = board.corners_wall_m();
  // Direct linear transform with h22 = 1: 8 equations, 8 unknowns. Solved in board-local,
  // unit-scaled coordinates for conditioning, then composed back.
  Eigen::Matrix<double, 8, 8> a;
  Eigen::Matrix<double, 8, 1> b;
  for (int i = 0; i < 4; ++i) {
    const double x = (wall[i].x() - wall[0].x()) / board.width_m;
    const double y = (wall[i].y() - wall[0].y()) / board.height_m;
    const double u = calibration.board_corners_px[i].x(), v = calibration.board_corners_px[i].y();
    a.row(2 * i) << x, y, 1, 0, 0, 0, -u * x, -u * y;
    a.row(2 * i + 1) << 0, 0, 0, x, y, 1, -v * x, -v * y;
    b(2 * i) = u;
    b(2 * i + 1) = v;
  }
  const Eigen::Matrix<double, 8, 1> h = a.fullPivLu().solve(b);
  Eigen::Matrix3d local;
  local << h(0), h(1), h(2), h(3), h(4), h(5), h(6), h(7), 1.0;
  Eigen::Matrix3d wall_to_local;
  wall_to_local << 1.0 / board.width_m, 0, -wall[0].x() / board.width_m, 0, 1.0 / board.height_m,
      -wall[0].y() / board.height_m, 0, 0, 1;
  Homography out;
  out.wall_to_px = local * wall_to_local;
  const Eigen::Vector2d centre = board.lower_left_wall_m + Eigen::Vector2d(board.width_m, board.height_m) / 2;
  const double w_centre = out.wall_to_px.row(2).dot(centre.homogeneous());
  if (!out.wall_to_px.allFinite() || std::abs(w_centre) < 1e-12)
    return make_error("calibration: the homography is singular for these corners");
  out.wall_to_px /= w_centre;
  return out;
}

ProjectorCalibration framing_calibration(const BoardGeometry& board, const Eigen::Vector2d& stage_min_wall_m,
                                         const Eigen::Vector2d& stage_max_wall_m, int width_px, int height_px) {
  const Eigen::Vector2d extent = stage_max_wall_m - stage_min_wall_m;
  const double px_per_m = std::min(width_px / extent.x(), height_px / extent.y());
  const Eigen::Vector2d centre = (stage_min_wall_m + stage_max_wall_m) / 2;
  ProjectorCalibration c;
  c.width_px = width_px;
  c.height_px = height_px;
  const auto wall = board.corners_wall_m();
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector2d d = (wall[i] - centre) * px_per_m;
    c.board_corners_px[i] = Eigen::Vector2d(width_px / 2.0 + d.x(), height_px / 2.0 - d.y());
  }
  return c;
}

ProjectorCalibration default_stage_calibration(const BoardGeometry& board, int width_px, int height_px) {
  const Eigen::Vector2d min(board.lower_left_wall_m.x() - 1.18, 0.0);
  const Eigen::Vector2d max(board.lower_left_wall_m.x() + board.width_m + 1.18,
                            board.lower_left_wall_m.y() + board.height_m + 0.2);
  return framing_calibration(board, min, max, width_px, height_px);
}

}  // namespace kiosk::render
