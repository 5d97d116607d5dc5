// The mesh pass of gltf_import: triangle primitives skinned into model space, weights cut to 4,
// base colour textures to RGBA8, expression morph targets to model-space deltas.
#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include "charc/gltf_access.hpp"
#include "charc/import_detail.hpp"

namespace kiosk::charc::detail {
namespace {

struct Influence {
  int joint;
  double weight;
};

// The four largest influences, merged per joint and renormalised, as bytes summing to 255.
void quantise_weights(std::vector<Influence>& in, character::CharacterVertex& v, bool& dropped) {
  std::sort(in.begin(), in.end(), [](const Influence& a, const Influence& b) { return a.joint < b.joint; });
  std::vector<Influence> merged;
  for (const auto& i : in) {
    if (!merged.empty() && merged.back().joint == i.joint) merged.back().weight += i.weight;
    else merged.push_back(i);
  }
  std::sort(merged.begin(), merged.end(), [](const Influence& a, const Influence& b) { return a.weight > b.weight; });
  dropped = merged.size() > 4 && merged[4].weight > 1e-4;
  merged.resize(std::min<std::size_t>(merged.size(), 4));
  double total = 0;
  for (const auto& m : merged) total += m.weight;
  std::array<int, 4> q{};
  int sum = 0;
  for (std::size_t k = 0; k < merged.size(); ++k)
    sum += q[k] = static_cast<int>(std::floor(merged[k].weight / total * 255.0));
  q[0] += 255 - sum;  // the rounding remainder goes to the largest
  for (std::size_t k = 0; k < 4; ++k) {
    v.joints[k] = k < merged.size() ? static_cast<std::uint8_t>(merged[k].joint) : 0;
    v.weights[k] = static_cast<std::uint8_t>(q[k]);
  }
}

// RGBA8 from a decoded image of 1-4 channels of 8 or 16 bits, halved while too large.
bool to_rgba8(const tinygltf::Image& img, int max_px, SourceTexture& out) {
  const int ch = img.component, bits = img.bits;
  if (img.width <= 0 || img.height <= 0 || ch < 1 || ch > 4 || (bits != 8 && bits != 16)) return false;
  const std::size_t px = static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height);
  if (img.image.size() < px * static_cast<std::size_t>(ch * bits / 8)) return false;
  int w = img.width, h = img.height;
  std::vector<std::uint8_t> rgba(px * 4);
  for (std::size_t i = 0; i < px; ++i) {
    std::array<std::uint8_t, 4> c{0, 0, 0, 255};
    for (int k = 0; k < ch; ++k)
      c[static_cast<std::size_t>(k)] = img.image[(i * static_cast<std::size_t>(ch) + static_cast<std::size_t>(k)) *
                                                     static_cast<std::size_t>(bits / 8) +
                                                 (bits == 16 ? 1 : 0)];
    if (ch <= 2) c = {c[0], c[0], c[0], ch == 2 ? c[1] : std::uint8_t{255}};
    std::copy(c.begin(), c.end(), rgba.begin() + static_cast<std::ptrdiff_t>(i * 4));
  }
  while ((w > max_px || h > max_px) && w > 1 && h > 1) {
    const int nw = w / 2, nh = h / 2;
    std::vector<std::uint8_t> half(static_cast<std::size_t>(nw) * static_cast<std::size_t>(nh) * 4);
    for (int y = 0; y < nh; ++y)
      for (int x = 0; x < nw; ++x)
        for (int k = 0; k < 4; ++k) {
          auto at = [&](int xx, int yy) {
            return rgba[(static_cast<std::size_t>(yy) * static_cast<std::size_t>(w) + static_cast<std::size_t>(xx)) *
                            4 +
                        static_cast<std::size_t>(k)];
          };
          half[(static_cast<std::size_t>(y) * static_cast<std::size_t>(nw) + static_cast<std::size_t>(x)) * 4 +
               static_cast<std::size_t>(k)] =
              static_cast<std::uint8_t>(
                  (at(2 * x, 2 * y) + at(2 * x + 1, 2 * y) + at(2 * x, 2 * y + 1) + at(2 * x + 1, 2 * y + 1) + 2) / 4);
        }
    rgba = std::move(half);
    w = nw, h = nh;
  }
  out.width = w, out.height = h, out.rgba = std::move(rgba);
  return true;
}

struct Instance {  // one primitive of one mesh node, as it landed in the output
  int mesh, primitive;
  std::uint32_t first_vertex, vertex_count;
};

class MeshPass {
 public:
  MeshPass(const tinygltf::Model& model, const std::string& file, const SceneGraph& scene, const JointSet& joints,
           const ImportOptions& options, CharacterSource& out)
      : model_(model), file_(file), scene_(scene), joints_(joints), options_(options), out_(out) {}

  Status run() {
    for (int node : scene_.order) {
      const tinygltf::Node& n = model_.nodes[static_cast<std::size_t>(node)];
      if (n.mesh < 0) continue;
      if (static_cast<std::size_t>(n.mesh) >= model_.meshes.size())
        return make_error(file_ + ": node '" + n.name + "': mesh " + std::to_string(n.mesh) + " does not exist");
      if (n.skin >= 0 && n.skin != joints_.skin) {
        out_.warnings.push_back("node '" + n.name + "': skinned by another skin, skipped");
        continue;
      }
      const tinygltf::Mesh& mesh = model_.meshes[static_cast<std::size_t>(n.mesh)];
      for (std::size_t p = 0; p < mesh.primitives.size(); ++p)
        if (Status s = primitive(node, n.mesh, static_cast<int>(p)); !s) return s;
    }
    if (out_.indices.empty()) return make_error(file_ + ": no triangles in any mesh of the skin");
    return {};
  }

  Status morphs(const std::vector<Expression>& expressions);

 private:
  std::string label(int mesh, int primitive) const {
    return "mesh '" + model_.meshes[static_cast<std::size_t>(mesh)].name + "' primitive " + std::to_string(primitive);
  }
  Status primitive(int node, int mesh, int p);
  Status read_influences(const tinygltf::Primitive& prim, const std::string& what, std::size_t count,
                         int fallback_joint, std::vector<std::vector<Influence>>& out);
  int texture_of(const tinygltf::Material& material, const std::string& what);

  const tinygltf::Model& model_;
  const std::string& file_;
  const SceneGraph& scene_;
  const JointSet& joints_;
  const ImportOptions& options_;
  CharacterSource& out_;
  std::vector<Instance> instances_;
  std::vector<Eigen::Matrix3d> vertex_linear_;  // per output vertex: the bind skinning's linear part
  std::map<int, int> texture_of_image_;
};

Status MeshPass::read_influences(const tinygltf::Primitive& prim, const std::string& what, std::size_t count,
                                 int fallback_joint, std::vector<std::vector<Influence>>& out) {
  out.assign(count, {});
  for (int set = 0; set < 2; ++set) {
    const auto j = prim.attributes.find("JOINTS_" + std::to_string(set));
    const auto w = prim.attributes.find("WEIGHTS_" + std::to_string(set));
    if (j == prim.attributes.end() || w == prim.attributes.end()) break;
    auto js = read_uints(model_, j->second, 4, file_ + ": " + what + " " + j->first);
    if (!js) return js.error();
    auto ws = read_floats(model_, w->second, 4, file_ + ": " + what + " " + w->first);
    if (!ws) return ws.error();
    if (js->size() != count * 4 || ws->size() != count * 4)
      return make_error(file_ + ": " + what + ": " + j->first + " / " + w->first + " do not match POSITION's count");
    for (std::size_t v = 0; v < count; ++v)
      for (std::size_t k = 0; k < 4; ++k) {
        const float wt = (*ws)[v * 4 + k];
        if (wt <= 0) continue;
        const std::uint32_t slot = (*js)[v * 4 + k];
        if (slot >= joints_.joint_of_skin_slot.size())
          return make_error(file_ + ": " + what + ": vertex " + std::to_string(v) + " names joint " +
                            std::to_string(slot) + " of a skin with " +
                            std::to_string(joints_.joint_of_skin_slot.size()));
        out[v].push_back({static_cast<int>(slot), wt});
      }
  }
  for (auto& inf : out)
    if (inf.empty()) inf.push_back({-1 - fallback_joint, 1.0});  // negative: a joint, not a skin slot
  return {};
}

int MeshPass::texture_of(const tinygltf::Material& material, const std::string& what) {
  const int t = material.pbrMetallicRoughness.baseColorTexture.index;
  if (t < 0 || static_cast<std::size_t>(t) >= model_.textures.size()) return -1;
  const int image = model_.textures[static_cast<std::size_t>(t)].source;
  if (image < 0 || static_cast<std::size_t>(image) >= model_.images.size()) return -1;
  if (auto it = texture_of_image_.find(image); it != texture_of_image_.end()) return it->second;
  const tinygltf::Image& img = model_.images[static_cast<std::size_t>(image)];
  SourceTexture tex;
  tex.name = img.name.empty() ? img.uri : img.name;
  int index = -1;
  if (to_rgba8(img, options_.max_texture_px, tex)) {
    out_.textures.push_back(std::move(tex));
    index = static_cast<int>(out_.textures.size()) - 1;
  } else {
    out_.warnings.push_back(what + ": image " + std::to_string(image) + " '" + tex.name +
                            "' is missing or undecodable: drawn with the plain base colour");
  }
  texture_of_image_[image] = index;
  return index;
}

Status MeshPass::primitive(int node, int mesh, int p) {
  const tinygltf::Primitive& prim =
      model_.meshes[static_cast<std::size_t>(mesh)].primitives[static_cast<std::size_t>(p)];
  const std::string what = label(mesh, p);
  if (prim.mode != -1 && prim.mode != TINYGLTF_MODE_TRIANGLES) {
    out_.warnings.push_back(what + ": mode " + std::to_string(prim.mode) + " is not triangles, skipped");
    return {};
  }
  const auto pos_it = prim.attributes.find("POSITION");
  if (pos_it == prim.attributes.end()) return make_error(file_ + ": " + what + ": no POSITION");
  auto pos = read_floats(model_, pos_it->second, 3, file_ + ": " + what + " POSITION");
  if (!pos) return pos.error();
  const std::size_t count = pos->size() / 3;
  std::vector<float> normals, uvs, colours;
  if (auto it = prim.attributes.find("NORMAL"); it != prim.attributes.end()) {
    auto r = read_floats(model_, it->second, 3, file_ + ": " + what + " NORMAL");
    if (!r) return r.error();
    normals = std::move(*r);
  }
  if (auto it = prim.attributes.find("TEXCOORD_0"); it != prim.attributes.end()) {
    auto r = read_floats(model_, it->second, 2, file_ + ": " + what + " TEXCOORD_0");
    if (!r) return r.error();
    uvs = std::move(*r);
  }
  int colour_components = 0;
  if (auto it = prim.attributes.find("COLOR_0"); it != prim.attributes.end() && it->second >= 0 &&
                                                 static_cast<std::size_t>(it->second) < model_.accessors.size()) {
    colour_components = model_.accessors[static_cast<std::size_t>(it->second)].type == TINYGLTF_TYPE_VEC3 ? 3 : 4;
    auto r = read_floats(model_, it->second, colour_components, file_ + ": " + what + " COLOR_0");
    if (!r) return r.error();
    colours = std::move(*r);
  }
  if ((!normals.empty() && normals.size() != count * 3) || (!uvs.empty() && uvs.size() != count * 2) ||
      (!colours.empty() && colours.size() != count * static_cast<std::size_t>(colour_components)))
    return make_error(file_ + ": " + what + ": attribute counts differ");
  const bool skinned = model_.nodes[static_cast<std::size_t>(node)].skin >= 0;
  std::vector<std::vector<Influence>> influences;
  const int fallback = nearest_joint(scene_, joints_, node);
  if (skinned) {
    if (Status s = read_influences(prim, what, count, fallback, influences); !s) return s;
  } else {
    influences.assign(count, {{-1 - fallback, 1.0}});
  }

  std::array<double, 4> factor{1, 1, 1, 1};
  int texture = -1;
  if (prim.material >= 0 && static_cast<std::size_t>(prim.material) < model_.materials.size()) {
    const auto& m = model_.materials[static_cast<std::size_t>(prim.material)];
    for (std::size_t k = 0; k < 4 && k < m.pbrMetallicRoughness.baseColorFactor.size(); ++k)
      factor[k] = m.pbrMetallicRoughness.baseColorFactor[k];
    texture = texture_of(m, what);
  }
  if (out_.vertices.size() + count > (std::size_t{1} << 24))
    return make_error(file_ + ": " + what + ": more than 16M vertices in all");
  const auto first = static_cast<std::uint32_t>(out_.vertices.size());
  const Eigen::Affine3d& node_global = scene_.global[static_cast<std::size_t>(node)];
  for (std::size_t v = 0; v < count; ++v) {
    Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
    std::vector<Influence> joint_influences;
    double total = 0;
    for (const auto& inf : influences[v]) total += inf.weight;
    for (const auto& inf : influences[v]) {
      const bool direct = inf.joint < 0;  // a joint index (unskinned or unweighted vertex)
      const int joint = direct ? -1 - inf.joint : joints_.joint_of_skin_slot[static_cast<std::size_t>(inf.joint)];
      m += (direct ? node_global.matrix() : joints_.skin_matrix[static_cast<std::size_t>(inf.joint)]) *
           (inf.weight / total);
      joint_influences.push_back({joint, inf.weight});
    }
    character::CharacterVertex cv{};
    bool dropped = false;
    quantise_weights(joint_influences, cv, dropped);
    out_.influences_dropped += dropped ? 1 : 0;
    for (std::size_t k = 0; k < 4; ++k)
      if (cv.weights[k] > 0) out_.joints[cv.joints[k]].skinned = true;
    const Eigen::Vector4d p4 = m * Eigen::Vector4d((*pos)[v * 3], (*pos)[v * 3 + 1], (*pos)[v * 3 + 2], 1.0);
    const Eigen::Matrix3d lin = m.topLeftCorner<3, 3>();
    vertex_linear_.push_back(lin);
    Eigen::Vector3d n = normals.empty() ? Eigen::Vector3d::UnitY()
                                        : Eigen::Vector3d(normals[v * 3], normals[v * 3 + 1], normals[v * 3 + 2]);
    if (std::fabs(lin.determinant()) > 1e-12) n = lin.inverse().transpose() * n;
    if (n.norm() < 1e-12 || !n.allFinite()) n = Eigen::Vector3d::UnitY();
    n.normalize();
    for (int k = 0; k < 3; ++k) {
      cv.position_model[k] = static_cast<float>(p4[k]);
      cv.normal_model[k] = static_cast<float>(n[k]);
    }
    if (!uvs.empty()) cv.uv[0] = uvs[v * 2], cv.uv[1] = uvs[v * 2 + 1];
    for (std::size_t k = 0; k < 4; ++k) {
      double c = factor[k];
      if (!colours.empty() && k < static_cast<std::size_t>(colour_components))
        c *= colours[v * static_cast<std::size_t>(colour_components) + k];
      cv.colour[k] = static_cast<std::uint8_t>(std::lround(std::clamp(c, 0.0, 1.0) * 255.0));
    }
    out_.vertices.push_back(cv);
  }
  std::vector<std::uint32_t> idx;
  if (prim.indices >= 0) {
    auto r = read_uints(model_, prim.indices, 1, file_ + ": " + what + " indices");
    if (!r) return r.error();
    idx = std::move(*r);
  } else {
    for (std::size_t i = 0; i < count; ++i) idx.push_back(static_cast<std::uint32_t>(i));
  }
  if (idx.size() % 3 != 0)
    return make_error(file_ + ": " + what + ": " + std::to_string(idx.size()) + " indices, not whole triangles");
  SourceSubmesh sm;
  sm.name = model_.meshes[static_cast<std::size_t>(mesh)].name + "/" + std::to_string(p);
  sm.first_index = static_cast<std::uint32_t>(out_.indices.size());
  sm.index_count = static_cast<std::uint32_t>(idx.size());
  sm.texture = uvs.empty() ? -1 : texture;
  for (std::uint32_t i : idx) {
    if (i >= count)
      return make_error(file_ + ": " + what + ": index " + std::to_string(i) + " past its " + std::to_string(count) +
                        " vertices");
    out_.indices.push_back(first + i);
  }
  if (sm.index_count > 0) out_.submeshes.push_back(sm);
  instances_.push_back({mesh, p, first, static_cast<std::uint32_t>(count)});
  return {};
}

Status MeshPass::morphs(const std::vector<Expression>& expressions) {
  for (const Expression& e : expressions) {
    std::vector<Eigen::Vector3d> sum(out_.vertices.size(), Eigen::Vector3d::Zero());
    std::vector<bool> touched(out_.vertices.size(), false);
    for (const MorphBind& b : e.binds)
      for (const Instance& in : instances_) {
        if (in.mesh != b.mesh) continue;
        const auto& prim =
            model_.meshes[static_cast<std::size_t>(in.mesh)].primitives[static_cast<std::size_t>(in.primitive)];
        const std::string what = "expression '" + e.name + "': " + label(in.mesh, in.primitive);
        if (b.target < 0 || static_cast<std::size_t>(b.target) >= prim.targets.size())
          return make_error(file_ + ": " + what + ": morph target " + std::to_string(b.target) + " does not exist");
        const auto it = prim.targets[static_cast<std::size_t>(b.target)].find("POSITION");
        if (it == prim.targets[static_cast<std::size_t>(b.target)].end()) continue;
        auto d = read_floats(model_, it->second, 3, file_ + ": " + what + " target POSITION");
        if (!d) return d.error();
        if (d->size() != std::size_t{in.vertex_count} * 3)
          return make_error(file_ + ": " + what + ": target has " + std::to_string(d->size() / 3) + " deltas for " +
                            std::to_string(in.vertex_count) + " vertices");
        for (std::uint32_t v = 0; v < in.vertex_count; ++v) {
          const std::size_t o = in.first_vertex + v;
          sum[o] += vertex_linear_[o] * Eigen::Vector3d((*d)[v * 3], (*d)[v * 3 + 1], (*d)[v * 3 + 2]) * b.weight;
          touched[o] = true;
        }
      }
    SourceMorph m{e.name, e.role, {}};
    for (std::size_t v = 0; v < sum.size(); ++v)
      if (touched[v] && sum[v].norm() > 1e-7)
        m.deltas.push_back(
            {static_cast<std::uint32_t>(v),
             {static_cast<float>(sum[v].x()), static_cast<float>(sum[v].y()), static_cast<float>(sum[v].z())}});
    if (m.deltas.empty()) {
      out_.warnings.push_back("expression '" + e.name + "' moves no vertex of the skin's meshes");
      continue;
    }
    out_.morphs.push_back(std::move(m));
  }
  return {};
}

}  // namespace

Status import_meshes(const tinygltf::Model& model, const std::string& file, const SceneGraph& scene,
                     const JointSet& joints, const ImportOptions& options, CharacterSource& out,
                     const std::vector<Expression>& expressions) {
  MeshPass pass(model, file, scene, joints, options, out);
  if (Status s = pass.run(); !s) return s;
  return pass.morphs(expressions);
}

}  // namespace kiosk::charc::detail
