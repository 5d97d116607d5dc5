// Which node of a glTF file is which humanoid bone, and which morph targets are the mouth and
// blink presets: from VRM 1.0 (`VRMC_vrm`: humanoid.humanBones, expressions.preset), VRM 0.x
// (`VRM`: humanoid.humanBones, blendShapeMaster.blendShapeGroups), a bone-name map file
// (`--bone-map MAP.toml`, `[bones] hips = "pelvis"`), or the joint names themselves
// (runtime/character/humanoid.hpp roles_from_names: Unreal, Mixamo, CMU, ...).
#pragma once

#include <tiny_gltf.h>

#include <string>
#include <vector>

#include "character/character_format.hpp"
#include "core/result.hpp"

namespace kiosk::charc {

struct HumanoidMap {
  character::SourceKind kind = character::SourceKind::kGltfBoneNames;
  std::vector<int> role_of_node;  // per node: character::HumanBone, or -1
};

// `joint_nodes`: the skin's joints (a name-based map only looks at them). Errors name `file` and
// the bone / node ("guide.vrm: VRMC_vrm: humanBones.leftHand: node 99 does not exist").
Result<HumanoidMap> find_humanoid(const tinygltf::Model& model, const std::string& file,
                                  const std::string& bone_map_path, const std::vector<int>& joint_nodes);

struct MorphBind {
  int mesh = -1;    // the glTF mesh whose target it is
  int target = -1;  // morph target index in each of the mesh's primitives
  float weight = 1;
};

struct Expression {
  std::string name;
  character::MorphRole role = character::MorphRole::kOther;
  std::vector<MorphBind> binds;
};

// The presets the runtime drives (mouth aa/ih/ou/ee/oh, blink, blink left/right) with their
// morph target binds; from the VRM extension, or (plain glTF) from mesh.extras.targetNames.
Result<std::vector<Expression>> find_expressions(const tinygltf::Model& model, const std::string& file,
                                                 character::SourceKind kind);

}  // namespace kiosk::charc
