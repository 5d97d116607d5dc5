// Shared by the character tests: the default guide written as a .glb of any flavour, compiled
// in memory, and the real CC0 character's path.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "charc/compile.hpp"
#include "charc/gltf_import.hpp"
#include "character/character_view.hpp"
#include "core/file_io.hpp"
#include "guidechar/guide_model.hpp"
#include "guidechar/write_glb.hpp"

namespace kiosk::test {

inline std::filesystem::path scratch_dir() {
  auto dir = std::filesystem::temp_directory_path() / ("kiosk_character_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::string guide_glb(guidechar::GlbFlavour flavour, const guidechar::GuideOptions& options = {}) {
  const char* names[] = {"vrm1", "vrm0", "gltf"};
  const auto path = scratch_dir() / ("guide_" + std::string(names[static_cast<int>(flavour)]) + "_" +
                                     std::to_string(options.height_m) + "_" + std::to_string(options.segments) + "_" +
                                     std::to_string(options.texture_px) + (options.texture_grain ? "g" : "") + ".glb");
  const Status s = guidechar::write_glb(guidechar::make_guide(options), flavour, path.string());
  EXPECT_TRUE(s) << (s ? "" : s.error().message);
  return path.string();
}

inline Result<charc::CharacterSource> import_file(const std::string& path, const charc::ImportOptions& options = {}) {
  std::string warnings;
  auto model = charc::load_gltf_file(path, warnings);
  if (!model) return model.error();
  return charc::import_character(*model, path, options);
}

// The blob bytes of a source (they must outlive any CharacterView opened on them).
inline std::vector<std::byte> blob_of(const charc::CharacterSource& source) {
  auto writer = charc::compile_character(source, {}, {});
  EXPECT_TRUE(writer);
  auto bytes = writer->finish();
  EXPECT_TRUE(bytes);
  return *bytes;
}

inline std::string quaternius_path() {
  return std::string(KIOSK_REALDATA_DIR) + "/quaternius-base-character/Superhero_Male_FullBody.gltf";
}

}  // namespace kiosk::test
