// CharacterSource -> character.blob (runtime/character/character_format.hpp) through the one
// blob writer (runtime/blob/writer.hpp): local bind transforms from the model-space ones, the
// mouth and blink presets found among the morphs, the build id a hash of the input file.
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "blob/writer.hpp"
#include "charc/character_source.hpp"
#include "core/result.hpp"

namespace kiosk::charc {

struct CompileOptions {
  std::uint64_t content_version = 0;
};

Result<blob::BlobWriter> compile_character(const CharacterSource& source, std::span<const std::byte> input_bytes,
                                           const CompileOptions& options);

}  // namespace kiosk::charc
