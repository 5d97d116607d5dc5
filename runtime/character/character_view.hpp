// CharacterView: character.blob opened in place. open() checks the container (runtime/blob) and
// then everything inside the sections before any use: counts agree with the header, parents
// precede children, roles are real and unique, every vertex's joints exist and its weights sum
// to 255, indices and submeshes are in range, textures lie inside the pixel section, morph
// deltas name real vertices in ascending order, every float is finite. Errors name the blob,
// the section and the joint / mesh / texture / morph by name where it has one.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "blob/reader.hpp"
#include "character/character_format.hpp"
#include "core/result.hpp"
#include "skeleton/skeleton.hpp"

namespace kiosk::character {

class CharacterView {
 public:
  static Result<CharacterView> open(std::span<const std::byte> bytes, const std::string& name);

  const CharacterHeader& header() const { return *header_; }
  const std::string& name() const { return view_.name(); }
  std::string_view text(std::uint32_t offset) const;

  std::span<const CharacterJoint> joints() const { return joints_; }
  std::span<const CharacterVertex> vertices() const { return vertices_; }
  std::span<const std::uint32_t> indices() const { return indices_; }
  std::span<const Submesh> submeshes() const { return submeshes_; }
  std::span<const TextureRecord> textures() const { return textures_; }
  std::span<const MorphRecord> morphs() const { return morphs_; }
  std::span<const MorphDelta> deltas(const MorphRecord& morph) const {
    return deltas_.subspan(morph.first_delta, morph.delta_count);
  }
  // The RGBA8 pixels of a texture, rows top first.
  std::span<const std::byte> pixels(const TextureRecord& texture) const {
    return pixels_.subspan(texture.pixel_offset, std::size_t{texture.width} * texture.height * 4);
  }
  // The joint with `role` (HumanBone), or -1.
  int joint_with_role(int role) const;

  // The character's skeleton for forward kinematics (made at open): rest offsets are the bind
  // pose translations, so local rotations are the glTF node rotations; leaves with no weight
  // (the fingertip) are end sites.
  const Skeleton& skeleton() const { return skeleton_; }

 private:
  Status validate_joints();
  Status validate_mesh() const;
  Status validate_textures() const;
  Status validate_morphs() const;
  Status validate_header_indices() const;
  Error joint_error(std::size_t joint, const std::string& what) const;

  blob::BlobView view_;
  const CharacterHeader* header_ = nullptr;
  std::span<const char> strings_;
  std::span<const CharacterJoint> joints_;
  std::span<const CharacterVertex> vertices_;
  std::span<const std::uint32_t> indices_;
  std::span<const Submesh> submeshes_;
  std::span<const TextureRecord> textures_;
  std::span<const std::byte> pixels_;
  std::span<const MorphRecord> morphs_;
  std::span<const MorphDelta> deltas_;
  Skeleton skeleton_;
};

}  // namespace kiosk::character
