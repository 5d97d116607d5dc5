// A standing person as a few primitives, for the sim depth camera: ellipsoids for head, torso
// and pelvis, capsules for neck, arms (hanging), legs and feet. Proportions are fractions of
// the height (joint heights) and of height / 1.75 m (widths); the person faces the wall (-z)
// with the body's vertical axis through floor_xz_m, which is the position the tracker must
// find. World frame: x along the wall, y up, z out of the wall, metres.
#pragma once

#include <Eigen/Core>
#include <array>

namespace kiosk::hal::sim {

struct Capsule {
  Eigen::Vector3f a_world_m;
  Eigen::Vector3f b_world_m;
  float radius_m = 0;
};

struct Ellipsoid {
  Eigen::Vector3f center_world_m;
  Eigen::Vector3f radii_m;  // along world x, y, z
};

struct Body {
  std::array<Capsule, 11> capsules;
  std::array<Ellipsoid, 3> ellipsoids;
};

Body make_body(const Eigen::Vector2f& floor_xz_m, float height_m);

}  // namespace kiosk::hal::sim
