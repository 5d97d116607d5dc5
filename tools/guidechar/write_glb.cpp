#include "guidechar/write_glb.hpp"

#include <tiny_gltf.h>

#include <Eigen/Geometry>
#include <cstring>
#include <filesystem>

#include "core/file_io.hpp"

namespace kiosk::guidechar {
namespace {

using tinygltf::Value;

class BufferBuilder {
 public:
  explicit BufferBuilder(tinygltf::Model& m) : m_(m) { m_.buffers.emplace_back(); }

  // Appends `bytes` as a buffer view and an accessor over it; returns the accessor.
  int add(const void* data, std::size_t bytes, int component_type, int type, std::size_t count, int target,
          bool normalized = false) {
    auto& buf = m_.buffers[0].data;
    while (buf.size() % 4) buf.push_back(0);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = buf.size();
    view.byteLength = bytes;
    view.target = target;
    const auto* b = static_cast<const unsigned char*>(data);
    buf.insert(buf.end(), b, b + bytes);
    m_.bufferViews.push_back(view);
    tinygltf::Accessor a;
    a.bufferView = static_cast<int>(m_.bufferViews.size()) - 1;
    a.componentType = component_type;
    a.type = type;
    a.count = count;
    a.normalized = normalized;
    m_.accessors.push_back(a);
    return static_cast<int>(m_.accessors.size()) - 1;
  }

  int vec3(const std::vector<Eigen::Vector3f>& v, bool bounds) {
    std::vector<float> flat;
    for (const auto& p : v) flat.insert(flat.end(), {p.x(), p.y(), p.z()});
    const int a = add(flat.data(), flat.size() * 4, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, v.size(),
                      TINYGLTF_TARGET_ARRAY_BUFFER);
    if (bounds) {  // POSITION accessors must carry min and max
      Eigen::Vector3f lo = v.front(), hi = v.front();
      for (const auto& p : v) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
      m_.accessors[static_cast<std::size_t>(a)].minValues = {lo.x(), lo.y(), lo.z()};
      m_.accessors[static_cast<std::size_t>(a)].maxValues = {hi.x(), hi.y(), hi.z()};
    }
    return a;
  }

 private:
  tinygltf::Model& m_;
};

Eigen::Vector3f flip(const Eigen::Vector3f& p, bool vrm0) { return vrm0 ? Eigen::Vector3f(-p.x(), p.y(), -p.z()) : p; }

void add_nodes(const GuideModel& g, bool vrm0, tinygltf::Model& m) {
  for (std::size_t j = 0; j < g.joints.size(); ++j) {
    const auto& jt = g.joints[j];
    tinygltf::Node n;
    n.name = jt.name;
    const Eigen::Vector3f parent =
        jt.parent < 0 ? Eigen::Vector3f::Zero() : g.joints[static_cast<std::size_t>(jt.parent)].position_model;
    const Eigen::Vector3f t = flip(jt.position_model - parent, vrm0);
    n.translation = {t.x(), t.y(), t.z()};
    m.nodes.push_back(n);
  }
  for (std::size_t j = 0; j < g.joints.size(); ++j)
    if (g.joints[j].parent >= 0)
      m.nodes[static_cast<std::size_t>(g.joints[j].parent)].children.push_back(static_cast<int>(j));
}

void add_mesh(const GuideModel& g, bool vrm0, tinygltf::Model& m, BufferBuilder& bb) {
  std::vector<Eigen::Vector3f> pos, nrm, mouth, blink;
  std::vector<float> uv, weights;
  std::vector<std::uint8_t> joints;
  for (std::size_t v = 0; v < g.vertices.size(); ++v) {
    const auto& vx = g.vertices[v];
    pos.push_back(flip(vx.position, vrm0));
    nrm.push_back(flip(vx.normal, vrm0));
    mouth.push_back(flip(g.mouth_open_deltas[v], vrm0));
    blink.push_back(flip(g.blink_deltas[v], vrm0));
    uv.insert(uv.end(), {vx.uv.x(), vx.uv.y()});
    joints.insert(joints.end(), vx.joints.begin(), vx.joints.end());
    weights.insert(weights.end(), vx.weights.begin(), vx.weights.end());
  }
  tinygltf::Primitive p;
  p.mode = TINYGLTF_MODE_TRIANGLES;
  p.attributes["POSITION"] = bb.vec3(pos, true);
  p.attributes["NORMAL"] = bb.vec3(nrm, false);
  p.attributes["TEXCOORD_0"] = bb.add(uv.data(), uv.size() * 4, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC2,
                                      g.vertices.size(), TINYGLTF_TARGET_ARRAY_BUFFER);
  p.attributes["JOINTS_0"] = bb.add(joints.data(), joints.size(), TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                                    TINYGLTF_TYPE_VEC4, g.vertices.size(), TINYGLTF_TARGET_ARRAY_BUFFER);
  p.attributes["WEIGHTS_0"] = bb.add(weights.data(), weights.size() * 4, TINYGLTF_COMPONENT_TYPE_FLOAT,
                                     TINYGLTF_TYPE_VEC4, g.vertices.size(), TINYGLTF_TARGET_ARRAY_BUFFER);
  p.indices = bb.add(g.indices.data(), g.indices.size() * 4, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR,
                     g.indices.size(), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  p.targets.push_back({{"POSITION", bb.vec3(mouth, true)}});
  p.targets.push_back({{"POSITION", bb.vec3(blink, true)}});
  p.material = 0;
  tinygltf::Mesh mesh;
  mesh.name = "guide";
  mesh.primitives.push_back(p);
  mesh.weights = {0, 0};
  mesh.extras = Value(Value::Object{
      {"targetNames", Value(Value::Array{Value(std::string("mouth_open")), Value(std::string("blink"))})}});
  m.meshes.push_back(mesh);

  tinygltf::Skin skin;
  skin.name = "guide";
  std::vector<float> ibm;
  for (std::size_t j = 0; j < g.joints.size(); ++j) {
    skin.joints.push_back(static_cast<int>(j));
    const Eigen::Vector3f t = -flip(g.joints[j].position_model, vrm0);
    Eigen::Matrix4f inv = Eigen::Matrix4f::Identity();
    inv.block<3, 1>(0, 3) = t;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) ibm.push_back(inv(r, c));
  }
  skin.inverseBindMatrices =
      bb.add(ibm.data(), ibm.size() * 4, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_MAT4, g.joints.size(), -1);
  skin.skeleton = 0;
  m.skins.push_back(skin);
  tinygltf::Node node;
  node.name = "guide_mesh";
  node.mesh = 0;
  node.skin = 0;
  m.nodes.push_back(node);
}

void add_material(const GuideModel& g, tinygltf::Model& m) {
  tinygltf::Image img;
  img.name = "guide_palette";
  img.width = img.height = g.texture_px;
  img.component = 4;
  img.bits = 8;
  img.pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
  img.image = g.texture_rgba;
  img.mimeType = "image/png";
  m.images.push_back(img);
  tinygltf::Sampler s;
  s.magFilter = TINYGLTF_TEXTURE_FILTER_NEAREST;
  s.minFilter = TINYGLTF_TEXTURE_FILTER_NEAREST;
  m.samplers.push_back(s);
  tinygltf::Texture t;
  t.sampler = 0;
  t.source = 0;
  m.textures.push_back(t);
  tinygltf::Material mat;
  mat.name = "guide";
  mat.pbrMetallicRoughness.baseColorTexture.index = 0;
  mat.pbrMetallicRoughness.metallicFactor = 0;
  m.materials.push_back(mat);
}

Value obj(Value::Object o) { return Value(std::move(o)); }
Value str(const char* s) { return Value(std::string(s)); }

Value vrm1_extension(const GuideModel& g, int mesh_node) {
  Value::Object bones;
  for (std::size_t j = 0; j < g.joints.size(); ++j)
    if (g.joints[j].humanoid) bones[g.joints[j].name] = obj({{"node", Value(static_cast<int>(j))}});
  auto bind = [&](int index) {
    return obj(
        {{"morphTargetBinds",
          Value(Value::Array{obj({{"node", Value(mesh_node)}, {"index", Value(index)}, {"weight", Value(1.0)}})})}});
  };
  return obj({{"specVersion", str("1.0")},
              {"meta", obj({{"name", str("kiosk guide")},
                            {"authors", Value(Value::Array{str("route-guide kiosk project (generated)")})},
                            {"licenseUrl", str("https://vrm.dev/licenses/1.0/")}})},
              {"humanoid", obj({{"humanBones", Value(bones)}})},
              {"expressions", obj({{"preset", obj({{"aa", bind(0)}, {"blink", bind(1)}})}})},
              {"lookAt", obj({{"type", str("bone")}})}});
}

Value vrm0_extension(const GuideModel& g) {
  Value::Array bones;
  for (std::size_t j = 0; j < g.joints.size(); ++j)
    if (g.joints[j].humanoid)
      bones.push_back(obj({{"bone", Value(g.joints[j].name)}, {"node", Value(static_cast<int>(j))}}));
  auto group = [](const char* name, const char* preset, int index) {
    return obj(
        {{"name", str(name)},
         {"presetName", str(preset)},
         {"binds", Value(Value::Array{obj({{"mesh", Value(0)}, {"index", Value(index)}, {"weight", Value(100.0)}})})}});
  };
  return obj({{"exporterVersion", str("kiosk guidechar")},
              {"humanoid", obj({{"humanBones", Value(bones)}})},
              {"blendShapeMaster",
               obj({{"blendShapeGroups", Value(Value::Array{group("A", "a", 0), group("Blink", "blink", 1)})}})}});
}

}  // namespace

Status write_glb(const GuideModel& g, GlbFlavour flavour, const std::string& path) {
  const bool vrm0 = flavour == GlbFlavour::kVrm0;
  tinygltf::Model m;
  m.asset.version = "2.0";
  m.asset.generator = "kiosk guidechar";
  BufferBuilder bb(m);
  add_nodes(g, vrm0, m);
  add_mesh(g, vrm0, m, bb);
  add_material(g, m);
  const int mesh_node = static_cast<int>(m.nodes.size()) - 1;
  tinygltf::Scene scene;
  scene.nodes = {0, mesh_node};
  m.scenes.push_back(scene);
  m.defaultScene = 0;
  if (flavour == GlbFlavour::kVrm1) {
    m.extensions["VRMC_vrm"] = vrm1_extension(g, mesh_node);
    m.extensionsUsed.push_back("VRMC_vrm");
  } else if (vrm0) {
    m.extensions["VRM"] = vrm0_extension(g);
    m.extensionsUsed.push_back("VRM");
  }
  // Written beside the target and renamed over it: a failed run leaves the old file.
  const std::string tmp = path + ".tmp";
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToFile(&m, tmp, true, true, false, true))
    return make_error(path + ": could not write the glTF binary");
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) return make_error(path + ": " + ec.message());
  return {};
}

}  // namespace kiosk::guidechar
