// The character blob ("CHAR"): a skinned character compiled by tools/charc from a glTF / VRM
// file, in the container of runtime/blob (DESIGN.md §4). Everything is in the character's own
// model space in metres, y up, facing +z, in its bind pose (the pose the mesh was modelled in,
// usually a T-pose), with rigid joint transforms (glTF scale is baked into positions).
//
// Sections (plain-old-data, little-endian):
//   CHDR  one CharacterHeader
//   STRS  string table (joint, mesh, texture and morph names)
//   CJNT  CharacterJoint × joint_count (parents precede children)
//   CVTX  CharacterVertex × vertex_count (≤ 4 weights, sum 255)
//   CIDX  uint32 × index_count (triangles, counter-clockwise from outside)
//   CSUB  Submesh × submesh_count (index ranges drawn with one texture each)
//   CTEX  TextureRecord × texture_count, CPIX the RGBA8 pixels they point into
//   CMRP  MorphRecord × morph_count, CMDL MorphDelta (sparse position deltas)
#pragma once

#include <cstdint>

#include "blob/format.hpp"

namespace kiosk::character {

using blob::fourcc;

inline constexpr std::uint32_t kCharacterKind = fourcc("CHAR");
inline constexpr std::uint32_t kCharacterFormatVersion = 1;

inline constexpr std::uint32_t kTagHeader = fourcc("CHDR");
inline constexpr std::uint32_t kTagStrings = fourcc("STRS");
inline constexpr std::uint32_t kTagJoints = fourcc("CJNT");
inline constexpr std::uint32_t kTagVertices = fourcc("CVTX");
inline constexpr std::uint32_t kTagIndices = fourcc("CIDX");
inline constexpr std::uint32_t kTagSubmeshes = fourcc("CSUB");
inline constexpr std::uint32_t kTagTextures = fourcc("CTEX");
inline constexpr std::uint32_t kTagPixels = fourcc("CPIX");
inline constexpr std::uint32_t kTagMorphs = fourcc("CMRP");
inline constexpr std::uint32_t kTagMorphDeltas = fourcc("CMDL");

// The GPU palette (runtime/render's Joints block) holds 128 matrices; joint indices are bytes.
inline constexpr std::uint32_t kMaxJoints = 128;
inline constexpr std::uint32_t kMaxTextureSide = 8192;
inline constexpr std::int32_t kNoJoint = -1;

// Where the character came from (how its humanoid map was found).
enum class SourceKind : std::uint32_t { kGltfBoneNames = 0, kVrm0 = 1, kVrm1 = 2 };

struct CharacterHeader {
  std::uint32_t format_version;  // kCharacterFormatVersion
  std::uint32_t joint_count;
  std::uint32_t vertex_count;
  std::uint32_t index_count;
  std::uint32_t submesh_count;
  std::uint32_t texture_count;
  std::uint32_t morph_count;
  std::uint32_t source_kind;     // SourceKind
  std::int32_t fingertip_joint;  // the right index finger's tip (a leaf), or kNoJoint
  std::int32_t head_joint;       // role head, or kNoJoint
  std::int32_t left_eye_joint;   // role leftEye, or kNoJoint (gaze then turns the head only)
  std::int32_t right_eye_joint;
  std::int32_t mouth_morph;   // index into CMRP of the mouth-open preset ("aa"), or -1
  std::int32_t blink_morph;   // index into CMRP of the blink preset, or -1
  float standing_height_m;    // floor to crown in the bind pose
  std::uint32_t name_offset;  // the character's name, into STRS
  std::uint32_t reserved[8];
};
static_assert(sizeof(CharacterHeader) == 96);

enum JointFlag : std::uint32_t {
  kJointSkinned = 1u << 0,  // some vertex carries a weight for it
};

struct CharacterJoint {
  std::uint32_t name_offset;    // into STRS
  std::int32_t parent;          // -1 for the root (joint 0 only), else < own index
  std::int32_t role;            // HumanBone (humanoid.hpp), or -1
  std::uint32_t flags;          // JointFlag
  float rest_translation_m[3];  // bind pose, in the parent's frame
  float rest_rotation[4];       // bind pose local rotation, x y z w
  float bind_position_model_m[3];
  float bind_rotation_model[4];  // x y z w
  // The rest-pose difference: the world rotation that turns this bone's bind-pose direction
  // (joint -> its humanoid child) onto the canonical capture rest direction of its role (arms
  // and legs hanging down, spine up, feet forward; humanoid.hpp canonical_direction). Identity
  // for joints without a role.
  float to_canonical[4];  // x y z w
};
static_assert(sizeof(CharacterJoint) == 88);

struct CharacterVertex {
  float position_model[3];  // bind pose, metres
  float normal_model[3];
  float uv[2];
  std::uint8_t joints[4];
  std::uint8_t weights[4];  // 0..255, sum 255, unused ones 0
  std::uint8_t colour[4];   // base colour factor × vertex colour (RGBA8)
};
static_assert(sizeof(CharacterVertex) == 44);

struct Submesh {
  std::uint32_t first_index;  // into CIDX, a multiple of 3
  std::uint32_t index_count;  // a multiple of 3
  std::int32_t texture;       // into CTEX, or -1 (colour only)
  std::uint32_t name_offset;  // "mesh/primitive", into STRS
};
static_assert(sizeof(Submesh) == 16);

struct TextureRecord {
  std::uint32_t width;
  std::uint32_t height;
  std::uint64_t pixel_offset;  // bytes into CPIX; width * height * 4 bytes of RGBA8, rows top first
  std::uint32_t name_offset;
  std::uint32_t reserved;
};
static_assert(sizeof(TextureRecord) == 24);

// Expression presets the runtime drives (VRM 1.0 names; 0.x presets are mapped onto them).
enum class MorphRole : std::uint32_t {
  kOther = 0,
  kAa = 1,  // mouth open ("A" in VRM 0.x): driven by the voice's mouth openness
  kIh = 2,
  kOu = 3,
  kEe = 4,
  kOh = 5,
  kBlink = 6,  // both eyes closed
  kBlinkLeft = 7,
  kBlinkRight = 8,
};
inline constexpr std::uint32_t kMorphRoleCount = 9;

struct MorphRecord {
  std::uint32_t name_offset;
  std::uint32_t role;         // MorphRole
  std::uint32_t first_delta;  // into CMDL
  std::uint32_t delta_count;  // vertices ascending, each at most once
};
static_assert(sizeof(MorphRecord) == 16);

struct MorphDelta {
  std::uint32_t vertex;
  float delta_position_m[3];  // at full weight, model space
};
static_assert(sizeof(MorphDelta) == 16);

}  // namespace kiosk::character
