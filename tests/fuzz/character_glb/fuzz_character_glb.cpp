// libFuzzer target for charc's glTF binary import: TinyGLTF's parser (Debian's) and everything
// charc does with what it accepts (accessors bounds-checked, the humanoid map, skinning, morphs,
// textures), then the blob layout and CharacterView::open on the result.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <span>
#include <string>

#include "character/character_view.hpp"
#include "charc/compile.hpp"
#include "charc/gltf_import.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace kiosk;
  std::string warnings;
  auto model = charc::load_glb(std::as_bytes(std::span(data, size)), "fuzz.glb", warnings);
  if (!model) return 0;
  charc::ImportOptions options;
  options.max_texture_px = 64;
  auto source = charc::import_character(*model, "fuzz.glb", options);
  if (!source) return 0;
  auto writer = charc::compile_character(*source, {}, {});
  if (!writer) return 0;
  auto bytes = writer->finish();
  if (!bytes) return 0;
  auto view = character::CharacterView::open(*bytes, "fuzz.blob");
  // What charc writes, the runtime must accept.
  if (!view) {
    std::fprintf(stderr, "charc wrote a blob the runtime refuses: %s\n", view.error().message.c_str());
    __builtin_trap();
  }
  return 0;
}
