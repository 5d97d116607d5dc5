// Euler decomposition for the six Tait-Bryan orders, written once for all of them.
//
// For R = R_i(a) R_j(b) R_k(c) with (i, j, k) a permutation of (0, 1, 2) and s = +1 when the
// permutation is cyclic (XYZ, YZX, ZXY) and -1 otherwise, the matrix entries are
//   R(i,k) = s sin b,  R(j,k) = -s sin a cos b,  R(k,k) = cos a cos b,
//   R(i,j) = -s cos b sin c,  R(i,i) = cos b cos c,
// which gives b = asin(s R(i,k)), a = atan2(-s R(j,k), R(k,k)), c = atan2(-s R(i,j), R(i,i)).
#include "capture/euler.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>

namespace kiosk::capture {

namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kRadToDeg = 180.0 / std::numbers::pi;

Eigen::Vector3d axis(int index) { return Eigen::Vector3d::Unit(index); }

bool is_cyclic(const RotationOrder& order) { return (order.axes[1] - order.axes[0] + 3) % 3 == 1; }

}  // namespace

std::optional<RotationOrder> parse_rotation_order(std::string_view text) {
  if (text.size() != 3) return std::nullopt;
  RotationOrder order;
  std::array<bool, 3> seen{};
  for (std::size_t n = 0; n < 3; ++n) {
    const int c = std::toupper(static_cast<unsigned char>(text[n]));
    if (c < 'X' || c > 'Z' || seen[static_cast<std::size_t>(c - 'X')]) return std::nullopt;
    seen[static_cast<std::size_t>(c - 'X')] = true;
    order.axes[n] = c - 'X';
  }
  return order;
}

Eigen::Quaterniond euler_to_quaternion(const RotationOrder& order, const Eigen::Vector3d& degrees) {
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  for (int n = 0; n < 3; ++n) {
    q = q * Eigen::Quaterniond(Eigen::AngleAxisd(degrees[n] * kDegToRad, axis(order.axes[n])));
  }
  return q.normalized();
}

Eigen::Vector3d quaternion_to_euler(const RotationOrder& order, const Eigen::Quaterniond& q) {
  const Eigen::Matrix3d r = q.normalized().toRotationMatrix();
  const int i = order.axes[0];
  const int j = order.axes[1];
  const int k = order.axes[2];
  const double s = is_cyclic(order) ? 1.0 : -1.0;
  const double sin_b = std::clamp(s * r(i, k), -1.0, 1.0);
  const double b = std::asin(sin_b);
  double a = 0;
  double c = 0;
  if (std::abs(sin_b) < 1.0 - 1e-12) {
    a = std::atan2(-s * r(j, k), r(k, k));
    c = std::atan2(-s * r(i, j), r(i, i));
  } else {
    // Gimbal lock: only a ± c is defined. Take c = 0, so R R_j(b)^-1 = R_i(a), whose entries
    // (k, j) = s sin a and (j, j) = cos a.
    const Eigen::Matrix3d m = r * Eigen::AngleAxisd(-b, axis(j)).toRotationMatrix();
    a = std::atan2(s * m(k, j), m(j, j));
  }
  return Eigen::Vector3d(a, b, c) * kRadToDeg;
}

}  // namespace kiosk::capture
