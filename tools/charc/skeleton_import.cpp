// The skeleton pass of gltf_import: the node hierarchy in model space and the character's joints.
#include <algorithm>
#include <cmath>

#include "character/humanoid.hpp"
#include "charc/gltf_access.hpp"
#include "charc/import_detail.hpp"

namespace kiosk::charc::detail {
namespace {

using character::HumanBone;

Eigen::Affine3d local_transform(const tinygltf::Node& n) {
  Eigen::Affine3d t = Eigen::Affine3d::Identity();
  if (n.matrix.size() == 16) {
    Eigen::Matrix4d m;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) m(r, c) = n.matrix[static_cast<std::size_t>(c * 4 + r)];
    t.matrix() = m;
    return t;
  }
  if (n.translation.size() == 3) t.translate(Eigen::Vector3d(n.translation[0], n.translation[1], n.translation[2]));
  if (n.rotation.size() == 4) {
    Eigen::Quaterniond q(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]);
    if (q.norm() > 1e-9) t.rotate(q.normalized());
  }
  if (n.scale.size() == 3) t.scale(Eigen::Vector3d(n.scale[0], n.scale[1], n.scale[2]));
  return t;
}

// The rotation part of a model-space transform R S (scale along the node's axes, as glTF's TRS
// gives): its columns orthonormalised; false when mirrored or degenerate.
bool rotation_of(const Eigen::Matrix3d& linear, Eigen::Quaterniond& out) {
  const Eigen::Vector3d c0 = linear.col(0), c1 = linear.col(1), c2 = linear.col(2);
  if (!(c0.norm() > 1e-9 && c1.norm() > 1e-9 && c2.norm() > 1e-9) || !(linear.determinant() > 0)) return false;
  const Eigen::Vector3d x = c0.normalized();
  const Eigen::Vector3d y0 = c1 - x * x.dot(c1);
  if (!(y0.norm() > 1e-9)) return false;
  const Eigen::Vector3d y = y0.normalized();
  Eigen::Matrix3d r;
  r << x, y, x.cross(y);
  out = Eigen::Quaterniond(r).normalized();
  return true;
}

int pick_skin(const tinygltf::Model& model) {
  int best = -1;
  std::size_t most = 0;
  for (std::size_t s = 0; s < model.skins.size(); ++s)
    if (model.skins[s].joints.size() > most) most = model.skins[s].joints.size(), best = static_cast<int>(s);
  return best;
}

void add_joint(CharacterSource& out, std::string name, int parent, const Eigen::Affine3d& g,
               const Eigen::Quaterniond& r) {
  SourceJoint j;
  j.name = std::move(name);
  j.parent = parent;
  j.bind_position_model = g.translation().cast<float>();
  j.bind_rotation_model = r.cast<float>();
  out.joints.push_back(std::move(j));
}

// The right index finger's tip: a role-less leaf below the deepest finger joint, or a point
// added past it along the finger.
void find_fingertip(CharacterSource& out) {
  int deepest = -1;
  for (HumanBone b : {HumanBone::kRightIndexDistal, HumanBone::kRightIndexIntermediate, HumanBone::kRightIndexProximal,
                      HumanBone::kRightHand}) {
    for (std::size_t j = 0; j < out.joints.size() && deepest < 0; ++j)
      if (out.joints[j].role == static_cast<int>(b)) deepest = static_cast<int>(j);
    if (deepest >= 0) break;
  }
  if (deepest < 0) return;
  int leaf = deepest;
  for (bool descended = true; descended;) {
    descended = false;
    for (std::size_t c = static_cast<std::size_t>(leaf) + 1; c < out.joints.size(); ++c)
      if (out.joints[c].parent == leaf && out.joints[c].role < 0) {
        leaf = static_cast<int>(c);
        descended = true;
        break;
      }
  }
  bool has_child = false;
  for (const auto& j : out.joints) has_child = has_child || j.parent == leaf;
  if (leaf != deepest && !has_child) {
    out.fingertip_joint = leaf;
    return;
  }
  // No leaf: extend the last bone by 80 % (a finger's distal phalanx is about that of the middle
  // one), or 9 cm past a hand without fingers.
  const auto& d = out.joints[static_cast<std::size_t>(deepest)];
  const auto& p = out.joints[static_cast<std::size_t>(std::max(d.parent, 0))];
  Eigen::Vector3f dir = d.bind_position_model - p.bind_position_model;
  const bool hand = d.role == static_cast<int>(HumanBone::kRightHand);
  const float len = hand ? 0.09f : 0.8f * dir.norm();
  dir = dir.norm() > 1e-6f ? dir.normalized() : Eigen::Vector3f(-1, 0, 0);
  SourceJoint tip;
  tip.name = d.name + "_tip";
  tip.parent = deepest;
  tip.bind_position_model = d.bind_position_model + dir * len;
  tip.bind_rotation_model = d.bind_rotation_model;
  out.joints.push_back(tip);
  out.fingertip_joint = static_cast<int>(out.joints.size()) - 1;
}

Status require_roles(const CharacterSource& out, const std::string& file) {
  static const HumanBone kRequired[] = {HumanBone::kHips,          HumanBone::kHead,      HumanBone::kLeftUpperArm,
                                        HumanBone::kLeftLowerArm,  HumanBone::kLeftHand,  HumanBone::kRightUpperArm,
                                        HumanBone::kRightLowerArm, HumanBone::kRightHand, HumanBone::kLeftUpperLeg,
                                        HumanBone::kLeftLowerLeg,  HumanBone::kLeftFoot,  HumanBone::kRightUpperLeg,
                                        HumanBone::kRightLowerLeg, HumanBone::kRightFoot};
  std::string missing;
  for (HumanBone b : kRequired) {
    bool found = false;
    for (const auto& j : out.joints) found = found || j.role == static_cast<int>(b);
    if (!found) missing += (missing.empty() ? "" : ", ") + std::string(character::vrm_name(b));
  }
  if (missing.empty()) return {};
  return make_error(file + ": no joint for the humanoid bone(s) " + missing +
                    " (a VRM humanoid map, joint names charc knows, or --bone-map MAP.toml)");
}

}  // namespace

Result<SceneGraph> build_scene_graph(const tinygltf::Model& model, const std::string& file, bool turn_to_plus_z) {
  const std::size_t n = model.nodes.size();
  SceneGraph g;
  g.parent.assign(n, -1);
  g.global.assign(n, Eigen::Affine3d::Identity());
  g.in_scene.assign(n, false);
  for (std::size_t p = 0; p < n; ++p)
    for (int c : model.nodes[p].children) {
      if (c < 0 || static_cast<std::size_t>(c) >= n)
        return make_error(file + ": node " + std::to_string(p) + " '" + model.nodes[p].name + "': child " +
                          std::to_string(c) + " does not exist");
      if (g.parent[static_cast<std::size_t>(c)] >= 0 || static_cast<std::size_t>(c) == p)
        return make_error(file + ": node " + std::to_string(c) + " '" + model.nodes[static_cast<std::size_t>(c)].name +
                          "' has two parents");
      g.parent[static_cast<std::size_t>(c)] = static_cast<int>(p);
    }
  std::vector<int> roots;
  const int scene = model.defaultScene >= 0 ? model.defaultScene : 0;
  if (static_cast<std::size_t>(scene) < model.scenes.size())
    roots = model.scenes[static_cast<std::size_t>(scene)].nodes;
  else
    for (std::size_t i = 0; i < n; ++i)
      if (g.parent[i] < 0) roots.push_back(static_cast<int>(i));
  // VRM 0.x characters face -z; the product's frame (and glTF's, and VRM 1.0's) faces +z.
  Eigen::Affine3d base = Eigen::Affine3d::Identity();
  if (turn_to_plus_z) base.rotate(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitY()));
  std::vector<int> stack;
  for (auto it = roots.rbegin(); it != roots.rend(); ++it) {
    if (*it < 0 || static_cast<std::size_t>(*it) >= n || g.parent[static_cast<std::size_t>(*it)] >= 0)
      return make_error(file + ": scene root " + std::to_string(*it) + " is not a root node");
    stack.push_back(*it);
  }
  while (!stack.empty()) {
    const int node = stack.back();
    stack.pop_back();
    auto u = static_cast<std::size_t>(node);
    if (g.in_scene[u]) return make_error(file + ": node " + std::to_string(node) + " is reached twice (a cycle)");
    g.in_scene[u] = true;
    g.order.push_back(node);
    const int parent = g.parent[u];
    g.global[u] = (parent < 0 ? base : g.global[static_cast<std::size_t>(parent)]) * local_transform(model.nodes[u]);
    const auto& children = model.nodes[u].children;
    for (auto it = children.rbegin(); it != children.rend(); ++it) stack.push_back(*it);
  }
  return g;
}

int nearest_joint(const SceneGraph& scene, const JointSet& joints, int node) {
  for (int n = node; n >= 0; n = scene.parent[static_cast<std::size_t>(n)])
    if (joints.joint_of_node[static_cast<std::size_t>(n)] >= 0)
      return joints.joint_of_node[static_cast<std::size_t>(n)];
  return 0;
}

Result<JointSet> import_skeleton(const tinygltf::Model& model, const std::string& file, const SceneGraph& scene,
                                 const HumanoidMap& humanoid, CharacterSource& out) {
  JointSet js;
  js.skin = pick_skin(model);
  if (js.skin < 0) return make_error(file + ": no skin (a character needs a skinned mesh)");
  const tinygltf::Skin& skin = model.skins[static_cast<std::size_t>(js.skin)];
  const std::size_t n = model.nodes.size();
  std::vector<bool> is_joint(n, false);
  for (int j : skin.joints) {
    if (j < 0 || static_cast<std::size_t>(j) >= n || !scene.in_scene[static_cast<std::size_t>(j)])
      return make_error(file + ": skin '" + skin.name + "': joint node " + std::to_string(j) + " is not in the scene");
    if (is_joint[static_cast<std::size_t>(j)])
      return make_error(file + ": skin '" + skin.name + "': node " + std::to_string(j) + " listed twice");
    is_joint[static_cast<std::size_t>(j)] = true;
  }
  for (std::size_t i = 0; i < n; ++i)
    if (humanoid.role_of_node[i] >= 0 && scene.in_scene[i]) is_joint[i] = true;

  // Joints in the scene's depth-first order: a parent always precedes its child.
  js.joint_of_node.assign(n, -1);
  std::vector<int> nodes;
  for (int node : scene.order)
    if (is_joint[static_cast<std::size_t>(node)]) nodes.push_back(node);
  auto joint_parent_node = [&](int node) {
    for (int p = scene.parent[static_cast<std::size_t>(node)]; p >= 0; p = scene.parent[static_cast<std::size_t>(p)])
      if (is_joint[static_cast<std::size_t>(p)]) return p;
    return -1;
  };
  int roots = 0;
  for (int node : nodes) roots += joint_parent_node(node) < 0 ? 1 : 0;
  if (roots > 1) add_joint(out, "charc_root", -1, Eigen::Affine3d::Identity(), Eigen::Quaterniond::Identity());
  for (int node : nodes) {
    const auto u = static_cast<std::size_t>(node);
    Eigen::Quaterniond r;
    const std::string name = model.nodes[u].name.empty() ? "node" + std::to_string(node) : model.nodes[u].name;
    if (!rotation_of(scene.global[u].linear(), r))
      return make_error(file + ": joint '" + name + "': mirrored or degenerate scale");
    for (const auto& j : out.joints)
      if (j.name == name) return make_error(file + ": two joints named '" + name + "'");
    const int pn = joint_parent_node(node);
    add_joint(out, name, pn < 0 ? (roots > 1 ? 0 : -1) : js.joint_of_node[static_cast<std::size_t>(pn)],
              scene.global[u], r);
    out.joints.back().role = humanoid.role_of_node[u];
    js.joint_of_node[u] = static_cast<int>(out.joints.size()) - 1;
  }
  if (out.joints.size() > character::kMaxJoints)
    return make_error(file + ": skin '" + skin.name + "': " + std::to_string(out.joints.size()) + " joints, at most " +
                      std::to_string(character::kMaxJoints) + " (the GPU palette)");
  if (Status s = require_roles(out, file); !s) return s.error();

  std::vector<float> ibm;
  if (skin.inverseBindMatrices >= 0) {
    auto m = read_floats(model, skin.inverseBindMatrices, 16, file + ": skin '" + skin.name + "' inverseBindMatrices");
    if (!m) return m.error();
    if (m->size() != skin.joints.size() * 16)
      return make_error(file + ": skin '" + skin.name + "': " + std::to_string(m->size() / 16) +
                        " inverse bind matrices for " + std::to_string(skin.joints.size()) + " joints");
    ibm = std::move(*m);
  }
  for (std::size_t k = 0; k < skin.joints.size(); ++k) {
    const auto node = static_cast<std::size_t>(skin.joints[k]);
    js.joint_of_skin_slot.push_back(js.joint_of_node[node]);
    Eigen::Matrix4d inv = Eigen::Matrix4d::Identity();
    if (!ibm.empty())
      for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) inv(r, c) = ibm[k * 16 + static_cast<std::size_t>(c * 4 + r)];
    js.skin_matrix.push_back(scene.global[node].matrix() * inv);
  }
  find_fingertip(out);
  for (std::size_t j = 0; j < out.joints.size(); ++j) {
    const int role = out.joints[j].role;
    if (role == static_cast<int>(HumanBone::kHead)) out.head_joint = static_cast<int>(j);
    if (role == static_cast<int>(HumanBone::kLeftEye)) out.left_eye_joint = static_cast<int>(j);
    if (role == static_cast<int>(HumanBone::kRightEye)) out.right_eye_joint = static_cast<int>(j);
  }
  return js;
}

}  // namespace kiosk::charc::detail
