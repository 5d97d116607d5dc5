// Ray casting of the sim depth camera. Every ray starts at the camera centre and its direction
// has a camera-frame z of 1, so the ray parameter t of a hit is the depth a depth camera reports
// (distance along the optical axis, not along the ray). What depends only on the primitive and
// the camera centre is computed once per primitive (the "prepared" structs); per pixel only
// dot products with the ray direction remain.
#pragma once

#include <Eigen/Core>
#include <cmath>

#include "hal/sim/body_model.hpp"

namespace kiosk::hal::sim {

inline constexpr float kNoHit = INFINITY;

struct PreparedCapsule {
  Eigen::Vector3f ba, oa, ob;  // b - a, camera - a, camera - b
  float baba, baoa, c_side, oa2_r2, ob2_r2;

  PreparedCapsule(const Capsule& c, const Eigen::Vector3f& camera) {
    ba = c.b_world_m - c.a_world_m;
    oa = camera - c.a_world_m;
    ob = camera - c.b_world_m;
    baba = ba.dot(ba);
    baoa = ba.dot(oa);
    const float r2 = c.radius_m * c.radius_m;
    c_side = baba * oa.dot(oa) - baoa * baoa - r2 * baba;
    oa2_r2 = oa.dot(oa) - r2;
    ob2_r2 = ob.dot(ob) - r2;
  }

  // Nearest hit of the ray camera + t * rd (rd2 = |rd|^2), or kNoHit.
  float hit(const Eigen::Vector3f& rd, float rd2) const {
    const float bard = ba.dot(rd);
    const float rdoa = rd.dot(oa);
    const float a = baba * rd2 - bard * bard;
    const float b = baba * rdoa - baoa * bard;
    const float h = b * b - a * c_side;
    if (h < 0) return kNoHit;
    if (a > 1e-12f) {
      const float t = (-b - std::sqrt(h)) / a;
      const float y = baoa + t * bard;
      if (y > 0 && y < baba) return t > 0 ? t : kNoHit;
      return cap_hit(rd, rd2, y <= 0);
    }
    return cap_hit(rd, rd2, baoa + bard <= 0);
  }

 private:
  float cap_hit(const Eigen::Vector3f& rd, float rd2, bool at_a) const {
    const float b = rd.dot(at_a ? oa : ob);
    const float h = b * b - rd2 * (at_a ? oa2_r2 : ob2_r2);
    if (h < 0) return kNoHit;
    const float t = (-b - std::sqrt(h)) / rd2;
    return t > 0 ? t : kNoHit;
  }
};

struct PreparedEllipsoid {
  Eigen::Vector3f inv_radii, o;  // camera in the unit sphere's frame
  float c;

  PreparedEllipsoid(const Ellipsoid& e, const Eigen::Vector3f& camera) {
    inv_radii = e.radii_m.cwiseInverse();
    o = (camera - e.center_world_m).cwiseProduct(inv_radii);
    c = o.dot(o) - 1.0f;
  }

  float hit(const Eigen::Vector3f& rd) const {
    const Eigen::Vector3f d = rd.cwiseProduct(inv_radii);
    const float a = d.dot(d);
    const float b = o.dot(d);
    const float h = b * b - a * c;
    if (h < 0) return kNoHit;
    const float t = (-b - std::sqrt(h)) / a;
    return t > 0 ? t : kNoHit;
  }
};

}  // namespace kiosk::hal::sim
