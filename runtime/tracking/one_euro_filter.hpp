// The one-euro filter (Casiez, Roussel, Vogel, CHI 2012): an exponential smoother whose cutoff
// rises with the signal's speed, so a standing visitor is steady and a walking one has little
// lag. alpha(cutoff, dt) = 1 / (1 + tau / dt), tau = 1 / (2 pi cutoff).
#pragma once

#include <cmath>
#include <numbers>

namespace kiosk::tracking {

class OneEuroFilter {
 public:
  OneEuroFilter(float min_cutoff_hz, float beta_per_unit, float derivative_cutoff_hz)
      : min_cutoff_hz_(min_cutoff_hz), beta_(beta_per_unit), derivative_cutoff_hz_(derivative_cutoff_hz) {}

  void reset() { primed_ = false; }
  float value() const { return value_; }

  float update(float x, float dt_s) {
    if (!primed_) {
      primed_ = true;
      value_ = x;
      speed_ = 0;
      return value_;
    }
    if (dt_s <= 0) return value_;
    const float raw_speed = (x - value_) / dt_s;
    speed_ += alpha(derivative_cutoff_hz_, dt_s) * (raw_speed - speed_);
    const float cutoff_hz = min_cutoff_hz_ + beta_ * std::abs(speed_);
    value_ += alpha(cutoff_hz, dt_s) * (x - value_);
    return value_;
  }

 private:
  static float alpha(float cutoff_hz, float dt_s) {
    const float tau_s = 1.0f / (2.0f * std::numbers::pi_v<float> * cutoff_hz);
    return 1.0f / (1.0f + tau_s / dt_s);
  }

  float min_cutoff_hz_, beta_, derivative_cutoff_hz_;
  float value_ = 0, speed_ = 0;
  bool primed_ = false;
};

}  // namespace kiosk::tracking
