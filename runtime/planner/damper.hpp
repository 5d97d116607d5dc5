// Critically damped decay used by inertialisation (after D. Holden, "Spring-It-On", and
// D. Bollo, "Inertialization", GDC 2018): an offset x0 with velocity v0 returns to zero as
//   x(t) = (x0 + (v0 + y·x0)·t)·e^(−y·t),   y = 2·ln2 / halflife  (critical damping: ζ = 1)
// so the transition keeps the source's pose and velocity at t = 0 and settles without overshoot.
#pragma once

#include <cmath>

namespace kiosk::planner {

inline float halflife_to_damping(float halflife_s) { return (4.0f * 0.69314718f) / (halflife_s + 1e-5f); }

// Decays an offset `x` with velocity `v` over `dt` seconds, in place.
template <class T>
void decay_critical(T& x, T& v, float halflife_s, float dt_s) {
  float y = halflife_to_damping(halflife_s) / 2.0f;
  T j1 = v + x * y;
  float eydt = std::exp(-y * dt_s);
  x = (x + j1 * dt_s) * eydt;
  v = (v - j1 * (y * dt_s)) * eydt;
}

}  // namespace kiosk::planner
