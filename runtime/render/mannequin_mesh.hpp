// The mannequin: a closed, smooth-shaded body generated from a skeleton's rest pose — a
// tapered capsule (elliptical cross-section) per bone, an ellipsoid head with eyes, palms, and
// an index finger (from the finger joints, or on the hand bone when the skeleton has none).
// Proportions follow the skeleton's bone lengths; thicknesses scale with its standing height.
// Each vertex moves with the joint that owns its bone (rigid skinning, weights kept general:
// 4 joints per vertex), so the GPU skins it with one matrix per joint.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/result.hpp"
#include "skeleton/skeleton.hpp"

namespace kiosk::render {

struct MannequinVertex {
  float position_model[3];  // rest pose, model space, metres
  float normal_model[3];
  std::uint8_t joints[4];   // joint indices
  std::uint8_t weights[4];  // 0..255, sum 255
  std::uint8_t colour[4];   // RGBA8 of the body part (skin, shirt, trousers, shoes, eyes)
};

struct MannequinMesh {
  std::vector<MannequinVertex> vertices;
  std::vector<std::uint32_t> indices;             // triangles, counter-clockwise seen from outside
  std::vector<Eigen::Vector3f> rest_positions_model;  // per joint, FK of the rest pose
  float standing_height_m = 0;                    // feet to crown in the rest pose
  int triangle_count() const { return static_cast<int>(indices.size() / 3); }
};

struct MannequinOptions {
  // Around each ring. llvmpipe's cost is per triangle, and the mesh is drawn twice (fill,
  // outline): about 3k triangles keeps a 1080p frame in budget and the silhouette smooth.
  int torso_segments = 12;  // torso, pelvis, head
  int limb_segments = 10;
  int small_segments = 6;   // fingers, eyes
};

// Refuses an invalid skeleton, more than 128 joints (the skinning buffer) and a rest pose with
// no height.
Result<MannequinMesh> build_mannequin(const Skeleton& skeleton, const MannequinOptions& options = {});

}  // namespace kiosk::render
