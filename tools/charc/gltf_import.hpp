// glTF 2.0 (.glb or .gltf) -> CharacterSource: the skin's skeleton in its bind pose with rigid
// model-space transforms (scale baked into positions, VRM 0.x turned to face +z, feet on y = 0),
// the humanoid map (humanoid_map.hpp), every triangle primitive skinned into model space with at
// most 4 weights per vertex (the largest, renormalised), base colour textures decoded to RGBA8
// (a missing image is a warning: the mesh keeps its plain colour), and the mouth / blink presets'
// morph targets in model space. Errors name the file and the node, bone, mesh or image.
#pragma once

#include <tiny_gltf.h>

#include <cstddef>
#include <span>
#include <string>

#include "charc/character_source.hpp"
#include "core/result.hpp"

namespace kiosk::charc {

struct ImportOptions {
  std::string bone_map_path;  // a plain glTF's humanoid map (empty: from the joint names)
  int max_texture_px = 1024;  // longer sides are halved until they fit (GPU memory on the box)
};

// Loads `path` (binary glTF by its magic, else JSON glTF with its external files beside it).
Result<tinygltf::Model> load_gltf_file(const std::string& path, std::string& warnings);
// A .glb held in memory (tests, the fuzz target); `name` labels errors.
Result<tinygltf::Model> load_glb(std::span<const std::byte> bytes, const std::string& name, std::string& warnings);

Result<CharacterSource> import_character(const tinygltf::Model& model, const std::string& file,
                                         const ImportOptions& options);

}  // namespace kiosk::charc
