// The character as charc builds it from a glTF / VRM file, before it is laid out as a blob:
// plain vectors in the character's model space (metres, y up, facing +z, bind pose).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "character/character_format.hpp"

namespace kiosk::charc {

struct SourceJoint {
  std::string name;
  int parent = -1;
  int role = -1;  // character::HumanBone, or -1
  bool skinned = false;
  Eigen::Vector3f bind_position_model = Eigen::Vector3f::Zero();
  Eigen::Quaternionf bind_rotation_model = Eigen::Quaternionf::Identity();
  Eigen::Quaternionf to_canonical = Eigen::Quaternionf::Identity();
};

struct SourceTexture {
  std::string name;
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // rows top first
};

struct SourceMorph {
  std::string name;
  character::MorphRole role = character::MorphRole::kOther;
  std::vector<character::MorphDelta> deltas;  // vertices ascending
};

struct SourceSubmesh {
  std::string name;  // "mesh/primitive"
  std::uint32_t first_index = 0, index_count = 0;
  int texture = -1;
};

struct CharacterSource {
  std::string name;
  character::SourceKind kind = character::SourceKind::kGltfBoneNames;
  std::vector<SourceJoint> joints;  // parents precede children, joint 0 the root
  std::vector<character::CharacterVertex> vertices;
  std::vector<std::uint32_t> indices;
  std::vector<SourceSubmesh> submeshes;
  std::vector<SourceTexture> textures;
  std::vector<SourceMorph> morphs;
  int fingertip_joint = -1, head_joint = -1, left_eye_joint = -1, right_eye_joint = -1;
  float standing_height_m = 0;
  // What was dropped or worked around (missing images, extra weights cut, ...), for the report.
  std::vector<std::string> warnings;
  std::size_t influences_dropped = 0;  // vertices that had more than 4 weights
};

}  // namespace kiosk::charc
