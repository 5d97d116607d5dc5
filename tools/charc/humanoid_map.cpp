#include "charc/humanoid_map.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cctype>

#include "character/humanoid.hpp"
#include "charc/gltf_access.hpp"

namespace kiosk::charc {
namespace {

using character::HumanBone;
using character::MorphRole;

Status give(HumanoidMap& map, const tinygltf::Model& model, const std::string& where, const std::string& bone_name,
            int node, bool vrm0) {
  const auto bone = character::from_vrm_name(bone_name, vrm0);
  if (!bone) return {};  // a bone this product does not drive (VRM 0.x upperChest etc. are all known; extras ignored)
  if (node < 0 || static_cast<std::size_t>(node) >= model.nodes.size())
    return make_error(where + ": humanBones." + bone_name + ": node " + std::to_string(node) + " does not exist");
  auto& slot = map.role_of_node[static_cast<std::size_t>(node)];
  if (slot >= 0)
    return make_error(where + ": humanBones." + bone_name + ": node " + std::to_string(node) + " '" +
                      model.nodes[static_cast<std::size_t>(node)].name + "' is already " +
                      std::string(character::vrm_name(static_cast<HumanBone>(slot))));
  for (int r : map.role_of_node)
    if (r == static_cast<int>(*bone)) return make_error(where + ": humanBones." + bone_name + " given twice");
  slot = static_cast<int>(*bone);
  return {};
}

Status from_vrm1(const tinygltf::Value& ext, const tinygltf::Model& model, const std::string& file, HumanoidMap& map) {
  const std::string where = file + ": VRMC_vrm";
  const auto* humanoid = object_member(ext, "humanoid");
  const auto* bones = humanoid ? object_member(*humanoid, "humanBones") : nullptr;
  if (!bones) return make_error(where + ": no humanoid.humanBones");
  for (const auto& key : bones->Keys()) {
    const auto node = int_member(bones->Get(key), "node");
    if (!node) return make_error(where + ": humanBones." + key + ": no node index");
    if (Status s = give(map, model, where, key, *node, false); !s) return s;
  }
  return {};
}

Status from_vrm0(const tinygltf::Value& ext, const tinygltf::Model& model, const std::string& file, HumanoidMap& map) {
  const std::string where = file + ": VRM";
  const auto* humanoid = object_member(ext, "humanoid");
  const auto* bones = humanoid ? array_member(*humanoid, "humanBones") : nullptr;
  if (!bones) return make_error(where + ": no humanoid.humanBones");
  for (std::size_t i = 0; i < bones->ArrayLen(); ++i) {
    const auto& b = *element(*bones, i);
    const auto name = string_member(b, "bone");
    const auto node = int_member(b, "node");
    if (!name || !node) return make_error(where + ": humanBones[" + std::to_string(i) + "]: needs bone and node");
    if (Status s = give(map, model, where, *name, *node, true); !s) return s;
  }
  return {};
}

Status from_bone_map(const std::string& path, const tinygltf::Model& model, HumanoidMap& map) {
  toml::table doc;
  try {
    doc = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    return make_error(path + ":" + std::to_string(e.source().begin.line) + ": " + std::string(e.description()));
  }
  for (const auto& [key, value] : doc) {
    if (key.str() != "bones") return make_error(path + ": " + std::string(key.str()) + ": unknown key (only [bones])");
  }
  const auto* bones = doc["bones"].as_table();
  if (!bones) return make_error(path + ": no [bones] table");
  for (const auto& [key, value] : *bones) {
    const std::string bone(key.str());
    if (!character::from_vrm_name(bone))
      return make_error(path + ": bones." + bone + ": not a humanoid bone (VRM 1.0 names: hips, leftUpperArm, ...)");
    const auto* node_name = value.as_string();
    if (!node_name) return make_error(path + ": bones." + bone + ": must be a node name");
    int found = -1;
    for (std::size_t n = 0; n < model.nodes.size(); ++n)
      if (model.nodes[n].name == node_name->get()) found = static_cast<int>(n);
    if (found < 0) return make_error(path + ": bones." + bone + ": no node named '" + node_name->get() + "'");
    if (Status s = give(map, model, path, bone, found, false); !s) return s;
  }
  return {};
}

void from_names(const tinygltf::Model& model, const std::vector<int>& joint_nodes, HumanoidMap& map) {
  Skeleton s;
  for (int n : joint_nodes) {
    s.names.push_back(model.nodes[static_cast<std::size_t>(n)].name);
    s.parents.push_back(-1);
    s.rest_offsets.emplace_back(0, 0, 0);
    s.is_end_site.push_back(false);
  }
  const auto roles = character::roles_from_names(s);
  for (std::size_t i = 0; i < joint_nodes.size(); ++i)
    map.role_of_node[static_cast<std::size_t>(joint_nodes[i])] = roles[i];
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

MorphRole role_of_preset(const std::string& preset) {
  const std::string p = lower(preset);
  if (p == "aa" || p == "a") return MorphRole::kAa;
  if (p == "ih" || p == "i") return MorphRole::kIh;
  if (p == "ou" || p == "u") return MorphRole::kOu;
  if (p == "ee" || p == "e") return MorphRole::kEe;
  if (p == "oh" || p == "o") return MorphRole::kOh;
  if (p == "blink") return MorphRole::kBlink;
  if (p == "blinkleft" || p == "blink_l") return MorphRole::kBlinkLeft;
  if (p == "blinkright" || p == "blink_r") return MorphRole::kBlinkRight;
  return MorphRole::kOther;
}

// Plain glTF morph target names that mean a preset (ARKit, VRChat visemes, Blender habits).
MorphRole role_of_target_name(const std::string& name) {
  const std::string n = lower(name);
  for (const char* aa : {"aa", "a", "mouthopen", "mouth_open", "jawopen", "vrc.v_aa", "mouth_a", "fcl_mth_a"})
    if (n == aa) return MorphRole::kAa;
  for (const char* blink : {"blink", "eyeblink", "eyesclosed", "eyes_closed", "vrc.blink", "fcl_eye_close"})
    if (n == blink) return MorphRole::kBlink;
  if (n == "eyeblinkleft" || n == "blinkleft" || n == "blink_l") return MorphRole::kBlinkLeft;
  if (n == "eyeblinkright" || n == "blinkright" || n == "blink_r") return MorphRole::kBlinkRight;
  return MorphRole::kOther;
}

Result<std::vector<Expression>> vrm1_expressions(const tinygltf::Value& ext, const tinygltf::Model& model,
                                                 const std::string& file) {
  std::vector<Expression> out;
  const auto* expressions = object_member(ext, "expressions");
  const auto* preset = expressions ? object_member(*expressions, "preset") : nullptr;
  if (!preset) return out;
  for (const auto& key : preset->Keys()) {
    const MorphRole role = role_of_preset(key);
    if (role == MorphRole::kOther) continue;
    Expression e{key, role, {}};
    if (const auto* binds = array_member(preset->Get(key), "morphTargetBinds")) {
      for (std::size_t i = 0; i < binds->ArrayLen(); ++i) {
        const auto& b = *element(*binds, i);
        const auto node = int_member(b, "node");
        const auto index = int_member(b, "index");
        if (!node || !index || *node < 0 || static_cast<std::size_t>(*node) >= model.nodes.size())
          return make_error(file + ": VRMC_vrm: expressions.preset." + key + ".morphTargetBinds[" + std::to_string(i) +
                            "]: bad node or index");
        const int mesh = model.nodes[static_cast<std::size_t>(*node)].mesh;
        if (mesh < 0)
          return make_error(file + ": VRMC_vrm: expression " + key + ": node " + std::to_string(*node) +
                            " has no mesh");
        e.binds.push_back({mesh, *index, static_cast<float>(number_member(b, "weight").value_or(1.0))});
      }
    }
    if (!e.binds.empty()) out.push_back(std::move(e));
  }
  return out;
}

Result<std::vector<Expression>> vrm0_expressions(const tinygltf::Value& ext, const tinygltf::Model& model,
                                                 const std::string& file) {
  std::vector<Expression> out;
  const auto* master = object_member(ext, "blendShapeMaster");
  const auto* groups = master ? array_member(*master, "blendShapeGroups") : nullptr;
  if (!groups) return out;
  for (std::size_t g = 0; g < groups->ArrayLen(); ++g) {
    const auto& group = *element(*groups, g);
    const std::string preset = string_member(group, "presetName").value_or("");
    const MorphRole role = role_of_preset(preset);
    if (role == MorphRole::kOther) continue;
    Expression e{preset, role, {}};
    if (const auto* binds = array_member(group, "binds")) {
      for (std::size_t i = 0; i < binds->ArrayLen(); ++i) {
        const auto& b = *element(*binds, i);
        const auto mesh = int_member(b, "mesh");
        const auto index = int_member(b, "index");
        if (!mesh || !index || *mesh < 0 || static_cast<std::size_t>(*mesh) >= model.meshes.size())
          return make_error(file + ": VRM: blendShapeGroups[" + std::to_string(g) + "] (" + preset + ").binds[" +
                            std::to_string(i) + "]: bad mesh or index");
        // VRM 0.x weights are 0..100.
        e.binds.push_back({*mesh, *index, static_cast<float>(number_member(b, "weight").value_or(100.0) / 100.0)});
      }
    }
    if (!e.binds.empty()) out.push_back(std::move(e));
  }
  return out;
}

std::vector<Expression> named_targets(const tinygltf::Model& model) {
  std::vector<Expression> out;
  for (std::size_t m = 0; m < model.meshes.size(); ++m) {
    const auto* names = array_member(model.meshes[m].extras, "targetNames");
    if (!names) continue;
    for (std::size_t t = 0; t < names->ArrayLen(); ++t) {
      const auto* v = element(*names, t);
      if (!v || !v->IsString()) continue;
      const MorphRole role = role_of_target_name(v->Get<std::string>());
      if (role == MorphRole::kOther) continue;
      auto it = std::find_if(out.begin(), out.end(), [&](const Expression& e) { return e.role == role; });
      if (it == out.end()) it = out.insert(out.end(), Expression{v->Get<std::string>(), role, {}});
      it->binds.push_back({static_cast<int>(m), static_cast<int>(t), 1.0f});
    }
  }
  return out;
}

}  // namespace

Result<HumanoidMap> find_humanoid(const tinygltf::Model& model, const std::string& file,
                                  const std::string& bone_map_path, const std::vector<int>& joint_nodes) {
  HumanoidMap map;
  map.role_of_node.assign(model.nodes.size(), -1);
  Status s;
  if (auto it = model.extensions.find("VRMC_vrm"); it != model.extensions.end()) {
    map.kind = character::SourceKind::kVrm1;
    s = from_vrm1(it->second, model, file, map);
  } else if (auto it0 = model.extensions.find("VRM"); it0 != model.extensions.end()) {
    map.kind = character::SourceKind::kVrm0;
    s = from_vrm0(it0->second, model, file, map);
  } else if (!bone_map_path.empty()) {
    s = from_bone_map(bone_map_path, model, map);
  } else {
    from_names(model, joint_nodes, map);
  }
  if (!s) return s.error();
  return map;
}

Result<std::vector<Expression>> find_expressions(const tinygltf::Model& model, const std::string& file,
                                                 character::SourceKind kind) {
  if (kind == character::SourceKind::kVrm1) return vrm1_expressions(model.extensions.at("VRMC_vrm"), model, file);
  if (kind == character::SourceKind::kVrm0) return vrm0_expressions(model.extensions.at("VRM"), model, file);
  return named_targets(model);
}

}  // namespace kiosk::charc
