// Writes one planned take as a capture session delivers it: the guide's BVH (re-posed into the
// capture frame), the visitor's CSV track and the Anvil annotation with the states and contact
// tracks.
#pragma once

#include <string>

#include "core/result.hpp"
#include "dataset/dataset.hpp"
#include "performer/plan.hpp"
#include "skeleton/clip.hpp"

namespace kiosk::performer {

// Samples the plan at `fps` into a clip in the capture frame (metres).
Clip render_clip(const Body& body, const Skeleton& skeleton, const TakePlan& plan, double fps,
                 const dataset::BoardPose& board);

struct TakeFiles {
  std::string guide_bvh, visitor_csv, annotation_anvil;  // file names inside the folder
};

Status write_take(const std::string& dir, const TakeFiles& files, const Clip& clip, const TakePlan& plan, double fps,
                  const dataset::BoardPose& board, double units_per_metre);

}  // namespace kiosk::performer
