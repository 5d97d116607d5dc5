// charc's --report: what was compiled (joints with their humanoid roles, mesh, textures, morphs,
// the fingertip, eyes) and every warning.
#pragma once

#include <cstddef>
#include <string>

#include "charc/character_source.hpp"

namespace kiosk::charc {

std::string report_json(const CharacterSource& source, std::size_t blob_bytes, double seconds);

}  // namespace kiosk::charc
