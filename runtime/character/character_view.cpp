#include "character/character_view.hpp"

#include <cmath>
#include <utility>

#include "blob/strings.hpp"
#include "character/humanoid.hpp"

namespace kiosk::character {
namespace {

template <std::size_t N>
bool finite(const float (&v)[N]) {
  for (float f : v)
    if (!std::isfinite(f)) return false;
  return true;
}

template <class T>
Status take(const blob::BlobView& view, std::uint32_t tag, std::span<const T>& out, bool required) {
  auto arr = required ? view.required_array<T>(tag) : view.array<T>(tag);
  if (!arr) return arr.error();
  out = *arr;
  return {};
}

Status check_count(const blob::BlobView& v, std::uint32_t tag, std::size_t have, std::uint32_t header_says) {
  if (have == header_says) return {};
  return v.section_error(tag, std::to_string(have) + " records, the header says " + std::to_string(header_says));
}

bool unit_quaternion(const float (&q)[4]) {
  const float n = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
  return std::isfinite(n) && std::fabs(n - 1.0f) < 1e-3f;
}

}  // namespace

Result<CharacterView> CharacterView::open(std::span<const std::byte> bytes, const std::string& name) {
  auto blob = blob::BlobView::open(bytes, name, kCharacterKind);
  if (!blob) return blob.error();
  CharacterView c;
  c.view_ = std::move(*blob);
  const auto& v = c.view_;

  std::span<const CharacterHeader> header;
  if (Status s = take(v, kTagHeader, header, true); !s) return s.error();
  if (header.size() != 1) return v.section_error(kTagHeader, "expected exactly one record");
  c.header_ = header.data();
  const CharacterHeader& h = *c.header_;
  if (h.format_version != kCharacterFormatVersion)
    return v.section_error(kTagHeader, "character format " + std::to_string(h.format_version) + ", this reader reads " +
                                           std::to_string(kCharacterFormatVersion));

  auto strings = v.section(kTagStrings);
  if (!strings) return v.section_error(kTagStrings, "missing");
  c.strings_ = {reinterpret_cast<const char*>(strings->data()), strings->size()};
  if (auto bad = blob::first_invalid_utf8(c.strings_))
    return v.section_error(kTagStrings, "byte " + std::to_string(*bad) + " is not UTF-8");

  Status s;
  if (s = take(v, kTagJoints, c.joints_, true); !s) return s.error();
  if (s = take(v, kTagVertices, c.vertices_, true); !s) return s.error();
  if (s = take(v, kTagIndices, c.indices_, true); !s) return s.error();
  if (s = take(v, kTagSubmeshes, c.submeshes_, true); !s) return s.error();
  if (s = take(v, kTagTextures, c.textures_, false); !s) return s.error();
  if (s = take(v, kTagMorphs, c.morphs_, false); !s) return s.error();
  if (s = take(v, kTagMorphDeltas, c.deltas_, false); !s) return s.error();
  if (auto px = v.section(kTagPixels)) c.pixels_ = *px;

  if (s = check_count(v, kTagJoints, c.joints_.size(), h.joint_count); !s) return s.error();
  if (s = check_count(v, kTagVertices, c.vertices_.size(), h.vertex_count); !s) return s.error();
  if (s = check_count(v, kTagIndices, c.indices_.size(), h.index_count); !s) return s.error();
  if (s = check_count(v, kTagSubmeshes, c.submeshes_.size(), h.submesh_count); !s) return s.error();
  if (s = check_count(v, kTagTextures, c.textures_.size(), h.texture_count); !s) return s.error();
  if (s = check_count(v, kTagMorphs, c.morphs_.size(), h.morph_count); !s) return s.error();

  if (s = c.validate_joints(); !s) return s.error();
  if (s = c.validate_header_indices(); !s) return s.error();
  if (s = c.validate_mesh(); !s) return s.error();
  if (s = c.validate_textures(); !s) return s.error();
  if (s = c.validate_morphs(); !s) return s.error();
  return c;
}

std::string_view CharacterView::text(std::uint32_t offset) const {
  return blob::string_at(strings_, offset).value_or(std::string_view{});
}

int CharacterView::joint_with_role(int role) const {
  for (std::size_t j = 0; j < joints_.size(); ++j)
    if (joints_[j].role == role) return static_cast<int>(j);
  return -1;
}

Error CharacterView::joint_error(std::size_t joint, const std::string& what) const {
  return view_.section_error(kTagJoints, "joint " + std::to_string(joint) + " '" +
                                             std::string(text(joints_[joint].name_offset)) + "': " + what);
}

Status CharacterView::validate_joints() {
  if (joints_.empty()) return view_.section_error(kTagJoints, "no joints");
  if (joints_.size() > kMaxJoints)
    return view_.section_error(kTagJoints, std::to_string(joints_.size()) + " joints, at most " +
                                               std::to_string(kMaxJoints) + " can be skinned");
  std::vector<bool> role_taken(static_cast<std::size_t>(kHumanBoneCount), false);
  std::vector<bool> has_child(joints_.size(), false);
  for (std::size_t j = 0; j < joints_.size(); ++j) {
    const CharacterJoint& jt = joints_[j];
    if (!blob::string_at(strings_, jt.name_offset))
      return view_.section_error(kTagJoints, "joint " + std::to_string(j) + ": name outside STRS");
    if (j == 0 ? jt.parent != -1 : (jt.parent < 0 || static_cast<std::size_t>(jt.parent) >= j))
      return joint_error(j, "parent " + std::to_string(jt.parent) + " does not precede it (or a second root)");
    if (jt.parent >= 0) has_child[static_cast<std::size_t>(jt.parent)] = true;
    if (jt.role < -1 || jt.role >= kHumanBoneCount)
      return joint_error(j, "role " + std::to_string(jt.role) + " unknown");
    if (jt.role >= 0) {
      if (role_taken[static_cast<std::size_t>(jt.role)])
        return joint_error(
            j, std::string("humanoid bone ") + std::string(vrm_name(static_cast<HumanBone>(jt.role))) + " given twice");
      role_taken[static_cast<std::size_t>(jt.role)] = true;
    }
    if (!finite(jt.rest_translation_m) || !finite(jt.bind_position_model_m))
      return joint_error(j, "non-finite position");
    if (!unit_quaternion(jt.rest_rotation) || !unit_quaternion(jt.bind_rotation_model) ||
        !unit_quaternion(jt.to_canonical))
      return joint_error(j, "rotation is not a unit quaternion");
  }
  skeleton_ = Skeleton{};
  for (std::size_t j = 0; j < joints_.size(); ++j) {
    const CharacterJoint& jt = joints_[j];
    skeleton_.names.emplace_back(text(jt.name_offset));
    skeleton_.parents.push_back(jt.parent);
    skeleton_.rest_offsets.emplace_back(jt.rest_translation_m[0], jt.rest_translation_m[1], jt.rest_translation_m[2]);
    // The fingertip is the pointing end site even where a file weights it.
    const bool fingertip = static_cast<std::int32_t>(j) == header_->fingertip_joint;
    skeleton_.is_end_site.push_back(!has_child[j] && (fingertip || (jt.flags & kJointSkinned) == 0));
  }
  if (Status s = skeleton_.validate(); !s) return view_.section_error(kTagJoints, s.error().message);
  return {};
}

Status CharacterView::validate_header_indices() const {
  const CharacterHeader& h = *header_;
  const auto n = static_cast<std::int32_t>(joints_.size());
  struct Named {
    std::int32_t joint;
    const char* what;
  };
  for (Named x : {Named{h.fingertip_joint, "fingertip"}, Named{h.head_joint, "head"},
                  Named{h.left_eye_joint, "left eye"}, Named{h.right_eye_joint, "right eye"}})
    if (x.joint < -1 || x.joint >= n)
      return view_.section_error(kTagHeader,
                                 std::string(x.what) + " joint " + std::to_string(x.joint) + " out of range");
  const auto m = static_cast<std::int32_t>(morphs_.size());
  if (h.mouth_morph < -1 || h.mouth_morph >= m || h.blink_morph < -1 || h.blink_morph >= m)
    return view_.section_error(kTagHeader, "mouth or blink morph out of range");
  if (!std::isfinite(h.standing_height_m) || h.standing_height_m <= 0.05f || h.standing_height_m > 10.0f)
    return view_.section_error(kTagHeader, "standing height " + std::to_string(h.standing_height_m) + " m");
  if (h.source_kind > static_cast<std::uint32_t>(SourceKind::kVrm1))
    return view_.section_error(kTagHeader, "unknown source kind");
  if (!blob::string_at(strings_, h.name_offset)) return view_.section_error(kTagHeader, "name outside STRS");
  return {};
}

Status CharacterView::validate_mesh() const {
  if (vertices_.empty() || indices_.empty()) return view_.section_error(kTagVertices, "no mesh");
  for (std::size_t i = 0; i < vertices_.size(); ++i) {
    const CharacterVertex& vx = vertices_[i];
    if (!finite(vx.position_model) || !finite(vx.normal_model) || !finite(vx.uv))
      return view_.section_error(kTagVertices, "vertex " + std::to_string(i) + ": non-finite value");
    unsigned sum = 0;
    for (int k = 0; k < 4; ++k) {
      sum += vx.weights[k];
      if (vx.weights[k] > 0 && vx.joints[k] >= joints_.size())
        return view_.section_error(
            kTagVertices, "vertex " + std::to_string(i) + ": joint " + std::to_string(vx.joints[k]) + " out of range");
    }
    if (sum != 255)
      return view_.section_error(
          kTagVertices, "vertex " + std::to_string(i) + ": weights sum to " + std::to_string(sum) + ", not 255");
  }
  if (indices_.size() % 3 != 0) return view_.section_error(kTagIndices, "not whole triangles");
  for (std::size_t i = 0; i < indices_.size(); ++i)
    if (indices_[i] >= vertices_.size())
      return view_.section_error(kTagIndices, "index " + std::to_string(i) + " names vertex " +
                                                  std::to_string(indices_[i]) + " of " +
                                                  std::to_string(vertices_.size()));
  for (std::size_t k = 0; k < submeshes_.size(); ++k) {
    const Submesh& sm = submeshes_[k];
    const std::string label = "submesh " + std::to_string(k) + " '" + std::string(text(sm.name_offset)) + "': ";
    if (!blob::string_at(strings_, sm.name_offset))
      return view_.section_error(kTagSubmeshes, "submesh " + std::to_string(k) + ": name outside STRS");
    if (sm.first_index % 3 != 0 || sm.index_count % 3 != 0 || sm.first_index > indices_.size() ||
        sm.index_count > indices_.size() - sm.first_index)
      return view_.section_error(kTagSubmeshes, label + "index range outside CIDX");
    if (sm.texture < -1 || sm.texture >= static_cast<std::int32_t>(textures_.size()))
      return view_.section_error(kTagSubmeshes, label + "texture " + std::to_string(sm.texture) + " out of range");
  }
  return {};
}

Status CharacterView::validate_textures() const {
  for (std::size_t t = 0; t < textures_.size(); ++t) {
    const TextureRecord& tx = textures_[t];
    const std::string label = "texture " + std::to_string(t) + " '" + std::string(text(tx.name_offset)) + "': ";
    if (!blob::string_at(strings_, tx.name_offset))
      return view_.section_error(kTagTextures, "texture " + std::to_string(t) + ": name outside STRS");
    if (tx.width == 0 || tx.height == 0 || tx.width > kMaxTextureSide || tx.height > kMaxTextureSide)
      return view_.section_error(kTagTextures, label + std::to_string(tx.width) + "x" + std::to_string(tx.height));
    const std::uint64_t bytes = std::uint64_t{tx.width} * tx.height * 4;
    if (tx.pixel_offset > pixels_.size() || bytes > pixels_.size() - tx.pixel_offset)
      return view_.section_error(kTagTextures, label + "pixels outside CPIX");
  }
  return {};
}

Status CharacterView::validate_morphs() const {
  for (std::size_t m = 0; m < morphs_.size(); ++m) {
    const MorphRecord& mr = morphs_[m];
    if (!blob::string_at(strings_, mr.name_offset))
      return view_.section_error(kTagMorphs, "morph " + std::to_string(m) + ": name outside STRS");
    const std::string label = "morph " + std::to_string(m) + " '" + std::string(text(mr.name_offset)) + "': ";
    if (mr.role >= kMorphRoleCount) return view_.section_error(kTagMorphs, label + "unknown role");
    if (mr.first_delta > deltas_.size() || mr.delta_count > deltas_.size() - mr.first_delta)
      return view_.section_error(kTagMorphs, label + "deltas outside CMDL");
    std::int64_t previous = -1;
    for (const MorphDelta& d : deltas_.subspan(mr.first_delta, mr.delta_count)) {
      if (d.vertex >= vertices_.size() || std::int64_t{d.vertex} <= previous)
        return view_.section_error(kTagMorphDeltas,
                                   label + "vertex " + std::to_string(d.vertex) + " out of range or out of order");
      if (!finite(d.delta_position_m)) return view_.section_error(kTagMorphDeltas, label + "non-finite delta");
      previous = d.vertex;
    }
  }
  return {};
}

}  // namespace kiosk::character
