// The project's own default character, made from code: a stylised guide (rounded limbs, a big
// head with eyes and a mouth, a uniform of a few colours from a small palette texture) with a
// VRM humanoid skeleton in a T-pose, smooth weights across the joints, eye bones for the gaze,
// and two morph targets: the mouth opening ("aa") and the eyes closing ("blink").
// License-clean by construction: nothing in it comes from anyone else's model.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace kiosk::guidechar {

struct GuideJoint {
  std::string name;  // also the VRM humanoid bone name where `humanoid` is true
  int parent = -1;
  Eigen::Vector3f position_model = Eigen::Vector3f::Zero();  // T-pose, metres, facing +z
  bool humanoid = true;
};

struct GuideVertex {
  Eigen::Vector3f position = Eigen::Vector3f::Zero();
  Eigen::Vector3f normal = Eigen::Vector3f::UnitY();
  Eigen::Vector2f uv = Eigen::Vector2f::Zero();
  std::array<std::uint8_t, 4> joints{};
  std::array<float, 4> weights{1, 0, 0, 0};
};

struct GuideModel {
  std::vector<GuideJoint> joints;
  std::vector<GuideVertex> vertices;
  std::vector<std::uint32_t> indices;
  std::vector<Eigen::Vector3f> mouth_open_deltas;  // per vertex
  std::vector<Eigen::Vector3f> blink_deltas;       // per vertex
  int texture_px = 64;
  std::vector<std::uint8_t> texture_rgba;  // the palette, texture_px square
};

struct GuideOptions {
  float height_m = 1.65f;
  int segments = 12;           // around each limb: 6.7k triangles at 12
  int texture_px = 64;         // the palette's side (4 x 4 cells)
  bool texture_grain = false;  // per-pixel grain (a fabric look; big, incompressible test files)
};

GuideModel make_guide(const GuideOptions& options = {});

}  // namespace kiosk::guidechar
