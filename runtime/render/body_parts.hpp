// Which part of a person a bone is, from joint names (CMU, Bandai-Namco, Mixamo/Unreal and our
// own test skeleton spell them differently), and how thick that part is at a standing height of
// 1.70 m (Drillis & Contini proportions, reference/human-motion.md; scaled to the skeleton).
#pragma once

#include <cstdint>
#include <string_view>

#include "skeleton/skeleton.hpp"

namespace kiosk::render {

enum class BodyPart : std::uint8_t {
  kNone,  // not drawn (placement roots such as "joint_Root", zero-length bones)
  kTorso,
  kLowerTorso,
  kPelvis,
  kNeck,
  kHead,
  kClavicle,
  kUpperArm,
  kForearm,
  kHand,
  kFinger,
  kThumb,
  kThigh,
  kShank,
  kFoot,
  kToe,
  kOther,
};

// Cross-section of a bone at its two ends, metres at H = 1.70 m: `side` across the body,
// `depth` front to back (see mannequin_mesh.cpp for the axes).
struct BoneShape {
  float side_start_m, depth_start_m;
  float side_end_m, depth_end_m;
};

// The part of the bone from joint `parent` to joint `child` (the bone moves with `parent`).
BodyPart classify_bone(const Skeleton& skeleton, int parent, int child);

// Thickness of a part; torso parts vary with height, so pass the rest-pose heights of both
// ends as fractions of standing height.
BoneShape bone_shape(BodyPart part, float start_height_frac, float end_height_frac, float bone_length_m);

// Flat colour of each part (linear RGB 0..1): skin, shirt, trousers, shoes.
void part_colour(BodyPart part, float out_rgb[3]);

}  // namespace kiosk::render
