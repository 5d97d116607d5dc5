#include "charc/gltf_import.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "character/humanoid.hpp"
#include "charc/import_detail.hpp"
#include "core/file_io.hpp"

namespace kiosk::charc {
namespace {

std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

// Images that cannot be decoded (or are missing) are a warning, never a failed load: the mesh
// keeps its plain colour.
bool load_image_or_warn(tinygltf::Image* image, const int index, std::string* err, std::string* warn, int w, int h,
                        const unsigned char* bytes, int size, void* user) {
  std::string image_err;
  if (tinygltf::LoadImageData(image, index, &image_err, warn, w, h, bytes, size, user)) return true;
  if (warn) *warn += "image " + std::to_string(index) + ": " + trimmed(image_err) + "\n";
  image->image.clear();
  (void)err;
  return true;
}

// The joints' roles' rest differences (humanoid.hpp), and the feet put on y = 0.
void finish(CharacterSource& out) {
  float min_y = std::numeric_limits<float>::max(), max_y = std::numeric_limits<float>::lowest();
  for (const auto& v : out.vertices) {
    min_y = std::min(min_y, v.position_model[1]);
    max_y = std::max(max_y, v.position_model[1]);
  }
  for (auto& v : out.vertices) v.position_model[1] -= min_y;
  for (auto& j : out.joints) j.bind_position_model.y() -= min_y;
  out.standing_height_m = max_y - min_y;

  Skeleton s;
  std::vector<int> roles;
  std::vector<Eigen::Vector3f> positions;
  for (const auto& j : out.joints) {
    s.names.push_back(j.name);
    s.parents.push_back(j.parent);
    s.rest_offsets.emplace_back(0, 0, 0);
    s.is_end_site.push_back(false);
    roles.push_back(j.role);
    positions.push_back(j.bind_position_model);
  }
  const auto diffs = character::rest_differences(s, roles, positions);
  for (std::size_t j = 0; j < out.joints.size(); ++j) out.joints[j].to_canonical = diffs[j];
}

template <std::size_t N>
bool finite(const float (&v)[N]) {
  for (float f : v)
    if (!std::isfinite(f)) return false;
  return true;
}

// What the blob may only hold finite: transforms that overflow (huge scales, degenerate inverse
// bind matrices) are refused here, naming the joint, mesh vertex or morph, rather than written.
Status check_finite(const CharacterSource& out, const std::string& file) {
  for (const auto& j : out.joints)
    if (!j.bind_position_model.allFinite() || !j.bind_rotation_model.coeffs().allFinite() ||
        !j.to_canonical.coeffs().allFinite())
      return make_error(file + ": joint '" + j.name + "': its transform is not finite");
  for (std::size_t v = 0; v < out.vertices.size(); ++v) {
    const auto& x = out.vertices[v];
    if (!finite(x.position_model) || !finite(x.normal_model) || !finite(x.uv))
      return make_error(file + ": vertex " + std::to_string(v) +
                        " is not finite after skinning into the bind pose (inverse bind matrices?)");
  }
  for (const auto& m : out.morphs)
    for (const auto& d : m.deltas)
      if (!finite(d.delta_position_m)) return make_error(file + ": expression '" + m.name + "': a delta is not finite");
  return {};
}

}  // namespace

Result<tinygltf::Model> load_glb(std::span<const std::byte> bytes, const std::string& name, std::string& warnings) {
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(load_image_or_warn, nullptr);
  tinygltf::Model model;
  std::string err;
  if (bytes.size() > std::numeric_limits<unsigned int>::max()) return make_error(name + ": too large");
  const bool ok =
      loader.LoadBinaryFromMemory(&model, &err, &warnings, reinterpret_cast<const unsigned char*>(bytes.data()),
                                  static_cast<unsigned int>(bytes.size()), "");
  if (!ok) return make_error(name + ": not a readable glTF binary: " + trimmed(err.empty() ? warnings : err));
  return model;
}

Result<tinygltf::Model> load_gltf_file(const std::string& path, std::string& warnings) {
  auto bytes = read_file_bytes(path);
  if (!bytes) return bytes.error();
  const bool binary = bytes->size() >= 4 && std::memcmp(bytes->data(), "glTF", 4) == 0;
  if (binary) return load_glb(std::as_bytes(std::span(*bytes)), path, warnings);
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(load_image_or_warn, nullptr);
  tinygltf::Model model;
  std::string err;
  const auto slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "." : path.substr(0, slash);
  const std::string text(reinterpret_cast<const char*>(bytes->data()), bytes->size());
  if (!loader.LoadASCIIFromString(&model, &err, &warnings, text.c_str(), static_cast<unsigned int>(text.size()), dir))
    return make_error(path + ": not a readable glTF file: " + trimmed(err.empty() ? warnings : err));
  return model;
}

Result<CharacterSource> import_character(const tinygltf::Model& model, const std::string& file,
                                         const ImportOptions& options) {
  CharacterSource out;
  out.name = file.substr(file.find_last_of('/') == std::string::npos ? 0 : file.find_last_of('/') + 1);
  // The humanoid map first (VRM 0.x also decides the facing); the joint list it needs for a
  // name-based map is the biggest skin's.
  std::vector<int> skin_joints;
  for (const auto& skin : model.skins)
    if (skin.joints.size() > skin_joints.size()) skin_joints = skin.joints;
  for (int j : skin_joints)
    if (j < 0 || static_cast<std::size_t>(j) >= model.nodes.size())
      return make_error(file + ": skin joint node " + std::to_string(j) + " does not exist");
  auto humanoid = find_humanoid(model, file, options.bone_map_path, skin_joints);
  if (!humanoid) return humanoid.error();
  out.kind = humanoid->kind;
  auto scene = detail::build_scene_graph(model, file, out.kind == character::SourceKind::kVrm0);
  if (!scene) return scene.error();
  auto joints = detail::import_skeleton(model, file, *scene, *humanoid, out);
  if (!joints) return joints.error();
  auto expressions = find_expressions(model, file, out.kind);
  if (!expressions) return expressions.error();
  if (Status s = detail::import_meshes(model, file, *scene, *joints, options, out, *expressions); !s) return s.error();
  finish(out);
  if (Status s = check_finite(out, file); !s) return s.error();
  if (out.standing_height_m < 0.3f || out.standing_height_m > 3.0f)
    out.warnings.push_back("standing height " + std::to_string(out.standing_height_m) +
                           " m: glTF is in metres; is the file scaled?");
  if (!(out.standing_height_m > 0.05f)) return make_error(file + ": the mesh has no height");
  if (!(out.standing_height_m <= 10.0f))
    return make_error(file + ": the mesh is " + std::to_string(out.standing_height_m) +
                      " m tall: glTF is in metres, and no character is that tall");
  return out;
}

}  // namespace kiosk::charc
