// Whether two takes share one skeleton, as mgc (one motion graph) and performer --check (one
// set of joint measures) need: the same joint names and parents, and the same bones. A joint
// with position channels (the root, or e.g. the Bandai-Namco clips' Hips under their root)
// moves on its own: its OFFSET is where the take starts, not a bone, so it is not compared;
// nor is an end site of zero length in either take.
#pragma once

#include <string>

#include "capture/bvh.hpp"
#include "core/result.hpp"

namespace kiosk::dataset {

// Bones agree when their lengths differ by at most this, or this share of the length.
inline constexpr double kBoneLengthToleranceM = 0.005;
inline constexpr double kBoneLengthToleranceShare = 0.02;

// `take` names the second clip in the error (e.g. its file).
Status same_skeleton(const capture::BvhClip& first, const capture::BvhClip& other, const std::string& take);

}  // namespace kiosk::dataset
