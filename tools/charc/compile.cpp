#include "charc/compile.hpp"

#include <cstring>

#include "blob/hash.hpp"
#include "blob/strings.hpp"
#include "character/character_format.hpp"

namespace kiosk::charc {
namespace {

using namespace kiosk::character;

void put(float (&dst)[3], const Eigen::Vector3f& v) {
  for (int k = 0; k < 3; ++k) dst[k] = v[k];
}
void put(float (&dst)[4], const Eigen::Quaternionf& q) {
  const Eigen::Quaternionf n = q.normalized();
  dst[0] = n.x(), dst[1] = n.y(), dst[2] = n.z(), dst[3] = n.w();
}

std::vector<CharacterJoint> joint_records(const CharacterSource& s, blob::StringTableBuilder& strings) {
  std::vector<CharacterJoint> out;
  for (const SourceJoint& j : s.joints) {
    CharacterJoint r{};
    r.name_offset = strings.add(j.name);
    r.parent = j.parent;
    r.role = j.role;
    r.flags = j.skinned ? std::uint32_t{kJointSkinned} : 0u;
    Eigen::Vector3f t = j.bind_position_model;
    Eigen::Quaternionf q = j.bind_rotation_model;
    if (j.parent >= 0) {
      const SourceJoint& p = s.joints[static_cast<std::size_t>(j.parent)];
      const Eigen::Quaternionf pinv = p.bind_rotation_model.conjugate();
      t = pinv * (j.bind_position_model - p.bind_position_model);
      q = pinv * j.bind_rotation_model;
    }
    put(r.rest_translation_m, t);
    put(r.rest_rotation, q);
    put(r.bind_position_model_m, j.bind_position_model);
    put(r.bind_rotation_model, j.bind_rotation_model);
    put(r.to_canonical, j.to_canonical);
    out.push_back(r);
  }
  return out;
}

int morph_with_role(const CharacterSource& s, MorphRole role) {
  for (std::size_t m = 0; m < s.morphs.size(); ++m)
    if (s.morphs[m].role == role) return static_cast<int>(m);
  return -1;
}

}  // namespace

Result<blob::BlobWriter> compile_character(const CharacterSource& s, std::span<const std::byte> input_bytes,
                                           const CompileOptions& options) {
  blob::BlobWriter w(kCharacterKind);
  w.set_content_version(options.content_version);
  std::uint8_t id[16] = {};
  const std::uint64_t h = blob::hash_bytes(input_bytes);
  std::memcpy(id, &h, sizeof h);
  w.set_build_id(id);

  blob::StringTableBuilder strings;
  CharacterHeader header{};
  header.format_version = kCharacterFormatVersion;
  header.name_offset = strings.add(s.name);
  const auto joints = joint_records(s, strings);

  std::vector<Submesh> submeshes;
  for (const auto& sm : s.submeshes)
    submeshes.push_back({sm.first_index, sm.index_count, sm.texture, strings.add(sm.name)});

  std::vector<TextureRecord> textures;
  std::vector<std::byte> pixels;
  for (const auto& t : s.textures) {
    textures.push_back({static_cast<std::uint32_t>(t.width), static_cast<std::uint32_t>(t.height), pixels.size(),
                        strings.add(t.name), 0});
    const auto* b = reinterpret_cast<const std::byte*>(t.rgba.data());
    pixels.insert(pixels.end(), b, b + t.rgba.size());
  }

  std::vector<MorphRecord> morphs;
  std::vector<MorphDelta> deltas;
  for (const auto& m : s.morphs) {
    morphs.push_back({strings.add(m.name), static_cast<std::uint32_t>(m.role),
                      static_cast<std::uint32_t>(deltas.size()), static_cast<std::uint32_t>(m.deltas.size())});
    deltas.insert(deltas.end(), m.deltas.begin(), m.deltas.end());
  }

  header.joint_count = static_cast<std::uint32_t>(joints.size());
  header.vertex_count = static_cast<std::uint32_t>(s.vertices.size());
  header.index_count = static_cast<std::uint32_t>(s.indices.size());
  header.submesh_count = static_cast<std::uint32_t>(submeshes.size());
  header.texture_count = static_cast<std::uint32_t>(textures.size());
  header.morph_count = static_cast<std::uint32_t>(morphs.size());
  header.source_kind = static_cast<std::uint32_t>(s.kind);
  header.fingertip_joint = s.fingertip_joint;
  header.head_joint = s.head_joint;
  header.left_eye_joint = s.left_eye_joint;
  header.right_eye_joint = s.right_eye_joint;
  header.mouth_morph = morph_with_role(s, MorphRole::kAa);
  header.blink_morph = morph_with_role(s, MorphRole::kBlink);
  header.standing_height_m = s.standing_height_m;

  w.add_array(kTagHeader, std::span<const CharacterHeader>(&header, 1));
  w.add_array(kTagStrings, strings.bytes());
  w.add_array(kTagJoints, joints);
  w.add_array(kTagVertices, s.vertices);
  w.add_array(kTagIndices, s.indices);
  w.add_array(kTagSubmeshes, submeshes);
  if (!textures.empty()) {
    w.add_array(kTagTextures, textures);
    w.add_section(kTagPixels, pixels, pixels.size());
  }
  if (!morphs.empty()) {
    w.add_array(kTagMorphs, morphs);
    w.add_array(kTagMorphDeltas, deltas);
  }
  return w;
}

}  // namespace kiosk::charc
