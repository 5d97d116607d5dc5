#include "render/registration.hpp"

#include <Eigen/Dense>
#include <cmath>

namespace kiosk::render {
namespace {

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

std::string names(const std::array<PlacedMark, 4>& m, std::initializer_list<int> which) {
  std::string out;
  std::size_t k = 0;
  for (int i : which) {
    out += (k == 0 ? "" : (k + 1 == which.size() ? " and " : ", ")) + m[i].name;
    ++k;
  }
  return out;
}

// The orientation of the quad (+1 / -1), or an error naming the marks; `where` is "in the
// projector image" or "on the wall", `min_apart` the closest two marks may be.
Result<int> quad_orientation(const std::array<PlacedMark, 4>& m, bool image, double min_apart) {
  std::array<Eigen::Vector2d, 4> p;
  for (int i = 0; i < 4; ++i) p[i] = image ? m[i].px : m[i].wall_m;
  const std::string where = image ? " in the projector image" : " on the wall";
  for (int i = 0; i < 4; ++i) {
    if (!p[i].allFinite()) return make_error("calibration: mark " + m[i].name + " is not a finite number" + where);
    for (int j = i + 1; j < 4; ++j)
      if ((p[i] - p[j]).norm() < min_apart)
        return make_error("calibration: marks " + names(m, {i, j}) + " fall on the same spot" + where);
  }
  for (int skip = 3; skip >= 0; --skip) {
    int t[3], n = 0;
    for (int i = 0; i < 4; ++i)
      if (i != skip) t[n++] = i;
    const double area2 = std::abs(cross2(p[t[1]] - p[t[0]], p[t[2]] - p[t[0]]));
    const double scale = std::max((p[t[1]] - p[t[0]]).norm(), (p[t[2]] - p[t[0]]).norm());
    if (area2 < 1e-3 * scale * scale)
      return make_error("calibration: marks " + names(m, {t[0], t[1], t[2]}) + " lie on one line" + where +
                        " (degenerate)");
  }
  double sign = 0;
  for (int i = 0; i < 4; ++i) {
    const double turn = cross2(p[(i + 1) % 4] - p[i], p[(i + 2) % 4] - p[(i + 1) % 4]);
    if (sign == 0) sign = turn;
    if (turn * sign <= 0)
      return make_error("calibration: the marks do not go round a convex quad" + where + " in the order " +
                        names(m, {0, 1, 2, 3}) + " (check " + m[(i + 1) % 4].name + ")");
  }
  return sign > 0 ? 1 : -1;
}

// Similarity taking the points' centroid to 0 and their mean distance to sqrt(2) (Hartley).
Eigen::Matrix3d normaliser(const std::array<Eigen::Vector2d, 4>& p) {
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (const auto& q : p) c += q / 4;
  double d = 0;
  for (const auto& q : p) d += (q - c).norm() / 4;
  const double s = std::sqrt(2.0) / d;
  Eigen::Matrix3d t;
  t << s, 0, -s * c.x(), 0, s, -s * c.y(), 0, 0, 1;
  return t;
}

}  // namespace

Result<Homography> solve_mark_homography(const std::array<PlacedMark, 4>& marks) {
  auto in_image = quad_orientation(marks, true, 1.0);
  if (!in_image) return in_image.error();
  auto on_wall = quad_orientation(marks, false, 1e-3);
  if (!on_wall) return on_wall.error();
  // Wall is y-up, pixels y-down: an unmirrored projection turns the quad's winding round, a
  // mirrored one (rear projection) keeps it. Both are fine; a partial swap was refused above.
  std::array<Eigen::Vector2d, 4> wall, px;
  for (int i = 0; i < 4; ++i) wall[i] = marks[i].wall_m, px[i] = marks[i].px;
  const Eigen::Matrix3d tw = normaliser(wall), tp = normaliser(px);
  Eigen::Matrix<double, 8, 8> a;
  Eigen::Matrix<double, 8, 1> b;
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector2d w = (tw * wall[i].homogeneous()).hnormalized();
    const Eigen::Vector2d q = (tp * px[i].homogeneous()).hnormalized();
    a.row(2 * i) << w.x(), w.y(), 1, 0, 0, 0, -q.x() * w.x(), -q.x() * w.y();
    a.row(2 * i + 1) << 0, 0, 0, w.x(), w.y(), 1, -q.y() * w.x(), -q.y() * w.y();
    b(2 * i) = q.x(), b(2 * i + 1) = q.y();
  }
  const Eigen::Matrix<double, 8, 1> h = a.fullPivLu().solve(b);
  Eigen::Matrix3d local;
  local << h(0), h(1), h(2), h(3), h(4), h(5), h(6), h(7), 1.0;
  Homography out;
  out.wall_to_px = tp.inverse() * local * tw;
  if (!out.wall_to_px.allFinite() || std::abs(out.wall_to_px.determinant()) < 1e-300)
    return make_error("calibration: the homography is singular for marks " + names(marks, {0, 1, 2, 3}));
  return out;
}

Result<ProjectorCalibration> calibration_from_marks(const BoardGeometry& board, const std::array<PlacedMark, 4>& marks,
                                                    int width_px, int height_px) {
  auto h = solve_mark_homography(marks);
  if (!h) return h.error();
  // w must keep one sign over the marks and the board (nothing of it behind the projector).
  const double w_mark = h->wall_to_px.row(2).dot(marks[0].wall_m.homogeneous());
  ProjectorCalibration c;
  c.width_px = width_px, c.height_px = height_px;
  const auto corners = board.corners_wall_m();
  for (int i = 0; i < 4; ++i) {
    if (h->wall_to_px.row(2).dot(corners[i].homogeneous()) * w_mark <= 0)
      return make_error("calibration: with these marks the board's corners would fall behind the projector");
    c.board_corners_px[i] = h->to_px(corners[i]);
  }
  if (auto board_h = solve_board_homography(board, c); !board_h) return board_h.error();
  return c;
}

}  // namespace kiosk::render
