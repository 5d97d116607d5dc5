// The paper's three ways of making a map-explanation motion, kept selectable everywhere for
// evaluation: IK on a standing pose (Fig. 2), graph playback without correction (Fig. 3), and
// graph playback with fingertip correction (Fig. 4, the method).
#pragma once

#include <array>
#include <optional>
#include <string_view>

namespace kiosk::planner {

enum class Variant { kFull, kNoCorrection, kIkOnly };

inline std::string_view variant_name(Variant v) {
  switch (v) {
    case Variant::kFull:
      return "full";
    case Variant::kNoCorrection:
      return "no-correction";
    case Variant::kIkOnly:
      return "ik-only";
  }
  return "full";
}

// Every variant, in the order tools report them.
inline constexpr std::array<Variant, 3> all_variants() {
  return {Variant::kFull, Variant::kNoCorrection, Variant::kIkOnly};
}

inline std::optional<Variant> parse_variant(std::string_view name) {
  for (Variant v : all_variants())
    if (variant_name(v) == name) return v;
  return std::nullopt;
}

}  // namespace kiosk::planner
