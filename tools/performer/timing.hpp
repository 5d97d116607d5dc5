// Human timing: minimum-jerk profiles (Flash & Hogan 1985), Fitts' law durations, keyed
// channels that move between keys along minimum-jerk curves, and a portable random source.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace kiosk::performer {

// x(τ) = 10τ³ − 15τ⁴ + 6τ⁵ for τ in [0, 1]: zero velocity and acceleration at both ends,
// bell-shaped speed peaking at 1.875 D/T.
inline double minimum_jerk(double tau) {
  tau = std::clamp(tau, 0.0, 1.0);
  return tau * tau * tau * (10 + tau * (-15 + 6 * tau));
}

// A reach into a precise target decelerates longer than it accelerates (human-motion.md):
// minimum jerk on a warped clock that runs fast early and slow late; peak speed at ≈ 40 %.
inline double reach_profile(double tau) {
  tau = std::clamp(tau, 0.0, 1.0);
  return minimum_jerk(1.0 - std::pow(1.0 - tau, 1.3));
}

// Fitts' law MT = a + b log2(2D/W); a ≈ 0.1–0.2 s, b ≈ 0.1–0.15 s/bit for arm pointing.
inline double fitts_duration_s(double distance_m, double target_width_m, double a_s = 0.15, double b_s_per_bit = 0.12) {
  const double id = std::log2(std::max(1.0, 2.0 * distance_m / target_width_m));
  return a_s + b_s_per_bit * id;
}

// A head gaze shift (eyes leading, head following with a minimum-jerk-like profile) takes
// about 0.3–0.6 s for 60° and peaks near 5–8 rad/s for large shifts (human-motion.md, "gaze"):
// 0.25 s plus 4 ms per degree.
inline double gaze_shift_s(double angle_rad) { return 0.25 + 0.004 * std::abs(angle_rad) * 180 / M_PI; }

// Deterministic randomness: std::mt19937_64 with explicit formulas (uniform from the raw bits,
// normals by Box–Muller), because std:: distributions differ between standard libraries.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  double uniform() { return double(engine_() >> 11) * (1.0 / 9007199254740992.0); }  // [0,1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  int integer(int lo, int hi) {  // inclusive
    return lo + static_cast<int>(uniform() * (hi - lo + 1)) % (hi - lo + 1);
  }
  bool chance(double p) { return uniform() < p; }
  double normal(double mean = 0, double sd = 1) {
    const double u1 = std::max(uniform(), 1e-300), u2 = uniform();
    return mean + sd * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
  }
  std::uint64_t bits() { return engine_(); }

 private:
  std::mt19937_64 engine_;
};

enum class Profile { kMinimumJerk, kReach, kLinear };

// A value over time: keys in time order; between two keys the value moves along the key's
// profile (minimum jerk by default); before the first and after the last key it holds. Two keys
// at the same time make a jump.
template <class V>
class Channel {
 public:
  explicit Channel(V initial = V()) : initial_(initial) {}

  // Moves from the value at `t0` to `value`, arriving at `t1`.
  void move(double t0, double t1, const V& value, Profile profile = Profile::kMinimumJerk) {
    if (!keys_.empty() && keys_.back().t > t0) t0 = keys_.back().t;
    const V from = at(t0);
    keys_.push_back({t0, from, Profile::kLinear});
    keys_.push_back({std::max(t1, t0), value, profile});
  }
  // Holds the current value up to `t` then jumps (used while the value does not matter).
  void set(double t, const V& value) {
    if (!keys_.empty() && keys_.back().t > t) t = keys_.back().t;
    const V before = at(t);
    keys_.push_back({t, before, Profile::kLinear});
    keys_.push_back({t, value, Profile::kLinear});
  }
  V at(double t) const {
    if (keys_.empty()) return initial_;
    if (t >= keys_.back().t) return keys_.back().value;
    if (t < keys_.front().t) return keys_.front().value;
    auto it = std::upper_bound(keys_.begin(), keys_.end(), t, [](double x, const Key& k) { return x < k.t; });
    const Key& b = *it;
    const Key& a = *(it - 1);
    const double span = b.t - a.t;
    if (span <= 0) return b.value;
    const double tau = (t - a.t) / span;
    const double s = b.profile == Profile::kReach    ? reach_profile(tau)
                     : b.profile == Profile::kLinear ? tau
                                                     : minimum_jerk(tau);
    return a.value + (b.value - a.value) * s;
  }
  double last_time() const { return keys_.empty() ? 0.0 : keys_.back().t; }

 private:
  struct Key {
    double t;
    V value;
    Profile profile;
  };
  V initial_;
  std::vector<Key> keys_;
};

}  // namespace kiosk::performer
