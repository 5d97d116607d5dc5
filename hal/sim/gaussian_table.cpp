#include "hal/sim/gaussian_table.hpp"

#include <array>
#include <cmath>

namespace kiosk::hal::sim {
namespace {

constexpr int kBits = 12;
constexpr int kSize = 1 << kBits;

// Inverse of the normal CDF by bisection on erfc; run once, at first use.
float normal_quantile(double p) {
  double lo = -8, hi = 8;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (0.5 * std::erfc(-mid / std::sqrt(2.0)) < p ? lo : hi) = mid;
  }
  return static_cast<float>(0.5 * (lo + hi));
}

const std::array<float, kSize>& table() {
  static const std::array<float, kSize> t = [] {
    std::array<float, kSize> q{};
    for (int i = 0; i < kSize; ++i) q[static_cast<std::size_t>(i)] = normal_quantile((i + 0.5) / kSize);
    return q;
  }();
  return t;
}

}  // namespace

float standard_normal(std::uint64_t random_word) { return table()[random_word >> (64 - kBits)]; }

}  // namespace kiosk::hal::sim
