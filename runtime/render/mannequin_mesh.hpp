// The mannequin: a closed, smooth-shaded body generated from a skeleton's rest pose — a
// tapered capsule (elliptical cross-section) per bone, an ellipsoid head with eyes and a mouth,
// palms, and an index finger (from the finger joints, or on the hand bone when the skeleton has
// none).
// Proportions follow the skeleton's bone lengths; thicknesses scale with its standing height.
// Each vertex moves with the joint that owns its bone (rigid skinning, weights kept general:
// 4 joints per vertex), so the GPU skins it with one matrix per joint.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <span>
#include <vector>

#include "core/result.hpp"
#include "render/gpu_types.hpp"
#include "skeleton/skeleton.hpp"

namespace kiosk::render {

struct MannequinVertex {
  float position_model[3];  // rest pose, model space, metres
  float normal_model[3];
  std::uint8_t joints[4];   // joint indices
  std::uint8_t weights[4];  // 0..255, sum 255
  std::uint8_t colour[4];   // RGB of the body part (skin, shirt, trousers, shoes, eyes);
                            // A scales the outline width (thin parts get a thinner outline)
};

// The mouth: a dark flattened ellipsoid on the face below the eyes, moving with the head joint.
// Its triangles are the last `index_count` indices; the renderer draws them with their height
// scaled about the upper lip by the pose's mouth_open (mouth_matrix), so the lower lip drops.
struct MannequinMouth {
  int joint = -1;                                             // the head joint; -1: no head, no mouth
  Eigen::Vector3f upper_lip_model = Eigen::Vector3f::Zero();  // the pivot, bind pose, model space
  Eigen::Vector3f up_model = Eigen::Vector3f::UnitY();        // the head's up, bind pose
  std::uint32_t first_index = 0, index_count = 0;
  float closed_fraction = 0.2f;  // height when closed, as a fraction of the height wide open
};

struct MannequinMesh {
  std::vector<MannequinVertex> vertices;
  std::vector<std::uint32_t> indices;  // triangles, counter-clockwise seen from outside
  // The pose the mesh was built in (the bind pose), per joint, model space.
  std::vector<Eigen::Vector3f> rest_positions_model;
  std::vector<Eigen::Quaternionf> rest_rotations_model;
  float standing_height_m = 0;  // feet to crown in the rest pose
  MannequinMouth mouth;
  int triangle_count() const { return static_cast<int>(indices.size() / 3); }
};

struct MannequinOptions {
  // Around each ring. llvmpipe's cost is per triangle, and the mesh is drawn twice (fill,
  // outline): about 3k triangles keeps a 1080p frame in budget and the silhouette smooth.
  int torso_segments = 12;  // torso, pelvis, head
  int limb_segments = 8;
  int small_segments = 6;  // fingers, eyes
};

// A standing pose to build the mesh in, model space (FK output), one entry per joint. Needed
// when the skeleton's rest pose (all rotations identity) is not a standing figure, as in
// MotionBuilder exports whose bones lie along their local x axes (Bandai-Namco).
struct BindPose {
  std::span<const Eigen::Vector3f> positions_model;
  std::span<const Eigen::Quaternionf> rotations_model;
};

// Builds the mesh in the rest pose, or in `bind` when given. The figure's forward direction is
// taken from its feet (ankle -> toe), +z when it has none. Refuses an invalid skeleton, more
// than 128 joints (the skinning buffer), a bind pose of the wrong size and a figure with no
// height.
Result<MannequinMesh> build_mannequin(const Skeleton& skeleton, const MannequinOptions& options = {},
                                      const BindPose* bind = nullptr);

// The model-space transform of the mouth's vertices for an openness in 0..1 (clamped): a scale
// along the head's up axis about the upper lip, from closed_fraction (0) to 1 (wide open).
// Column-major, applied before skinning.
glm::mat4 mouth_matrix(const MannequinMouth& mouth, float openness);

}  // namespace kiosk::render
