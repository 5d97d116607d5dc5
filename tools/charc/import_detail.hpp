// Internal to gltf_import: the scene graph in model space and the joint set, shared by the
// skeleton pass (skeleton_import.cpp) and the mesh pass (mesh_import.cpp).
#pragma once

#include <tiny_gltf.h>

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "charc/character_source.hpp"
#include "charc/gltf_import.hpp"
#include "charc/humanoid_map.hpp"
#include "core/result.hpp"

namespace kiosk::charc::detail {

struct SceneGraph {
  std::vector<int> parent;              // per node, -1 for a root
  std::vector<int> order;               // nodes, parents first (depth-first from the scene's roots)
  std::vector<Eigen::Affine3d> global;  // per node, model space (VRM 0.x already turned to +z)
  std::vector<bool> in_scene;
};

struct JointSet {
  int skin = -1;
  std::vector<int> joint_of_node;            // per node, -1 when the node is no joint
  std::vector<int> joint_of_skin_slot;       // skin.joints[k] -> joint index
  std::vector<Eigen::Matrix4d> skin_matrix;  // per skin slot: global(joint) * inverseBind
};

Result<SceneGraph> build_scene_graph(const tinygltf::Model& model, const std::string& file, bool turn_to_plus_z);

// Joints (the skin's plus the humanoid's nodes), their parents, bind pose and roles into
// `out.joints`; the fingertip, head and eyes.
Result<JointSet> import_skeleton(const tinygltf::Model& model, const std::string& file, const SceneGraph& scene,
                                 const HumanoidMap& humanoid, CharacterSource& out);

// Primitives, textures and morphs into `out`.
Status import_meshes(const tinygltf::Model& model, const std::string& file, const SceneGraph& scene,
                     const JointSet& joints, const ImportOptions& options, CharacterSource& out,
                     const std::vector<Expression>& expressions);

// Joint nearest above `node` (itself included), or 0 (the root).
int nearest_joint(const SceneGraph& scene, const JointSet& joints, int node);

}  // namespace kiosk::charc::detail
