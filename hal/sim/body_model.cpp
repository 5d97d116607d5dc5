#include "hal/sim/body_model.hpp"

namespace kiosk::hal::sim {
namespace {

// A point of the body: x (width, scaled by w), y (fraction of the height), z (depth, scaled by w).
struct Frame {
  Eigen::Vector2f floor;
  float h;
  float w;
  Eigen::Vector3f at(float x, float y_frac, float z = 0) const {
    return {floor.x() + x * w, y_frac * h, floor.y() + z * w};
  }
};

}  // namespace

Body make_body(const Eigen::Vector2f& floor_xz_m, float height_m) {
  const Frame f{floor_xz_m, height_m, height_m / 1.75f};
  Body b;
  b.ellipsoids[0] = {f.at(0, 0.935f), {0.075f * f.w, 0.065f * height_m, 0.09f * f.w}};  // head
  b.ellipsoids[1] = {f.at(0, 0.67f), {0.17f * f.w, 0.155f * height_m, 0.11f * f.w}};    // torso
  b.ellipsoids[2] = {f.at(0, 0.53f), {0.16f * f.w, 0.06f * height_m, 0.10f * f.w}};     // pelvis
  int i = 0;
  b.capsules[i++] = {f.at(0, 0.82f), f.at(0, 0.88f), 0.05f * f.w};  // neck
  for (float side : {-1.0f, 1.0f}) {
    const Eigen::Vector3f hip = f.at(side * 0.09f, 0.50f), knee = f.at(side * 0.09f, 0.285f);
    const Eigen::Vector3f ankle = f.at(side * 0.09f, 0.05f), toe = f.at(side * 0.10f, 0.03f, -0.14f);
    const Eigen::Vector3f shoulder = f.at(side * 0.21f, 0.81f), elbow = f.at(side * 0.23f, 0.63f);
    const Eigen::Vector3f wrist = f.at(side * 0.24f, 0.475f, -0.03f);
    b.capsules[i++] = {hip, knee, 0.07f * f.w};
    b.capsules[i++] = {knee, ankle, 0.05f * f.w};
    b.capsules[i++] = {f.at(side * 0.09f, 0.03f), toe, 0.04f * f.w};
    b.capsules[i++] = {shoulder, elbow, 0.045f * f.w};
    b.capsules[i++] = {elbow, wrist, 0.038f * f.w};
  }
  return b;
}

}  // namespace kiosk::hal::sim
