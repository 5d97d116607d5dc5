// A route leg on the board as the planner uses it: a segment in the board frame (u, v in metres
// from the board's lower-left corner, n out of the wall), with the distances the planner needs.
#pragma once

#include <Eigen/Core>
#include <algorithm>

namespace kiosk::planner {

struct BoardSegment {
  Eigen::Vector2f start_uv = Eigen::Vector2f::Zero();
  Eigen::Vector2f end_uv = Eigen::Vector2f::Zero();

  float length_m() const { return (end_uv - start_uv).norm(); }
  Eigen::Vector2f at(float s) const { return start_uv + s * (end_uv - start_uv); }

  // Parameter in [0, 1] of the point of the segment closest to p.
  float project(const Eigen::Vector2f& p) const {
    Eigen::Vector2f d = end_uv - start_uv;
    float len2 = d.squaredNorm();
    if (len2 < 1e-12f) return 0.0f;
    return std::clamp((p - start_uv).dot(d) / len2, 0.0f, 1.0f);
  }

  // Distance in the board plane from p to the segment.
  float distance_uv(const Eigen::Vector2f& p) const { return (p - at(project(p))).norm(); }

  // Distance in 3-D from a point (u, v, n) to the segment on the board (n = 0).
  float distance(const Eigen::Vector3f& uvn) const {
    float in_plane = distance_uv(uvn.head<2>());
    return std::sqrt(in_plane * in_plane + uvn.z() * uvn.z());
  }
};

}  // namespace kiosk::planner
