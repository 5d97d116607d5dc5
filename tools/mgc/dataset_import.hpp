// dataset.toml -> MotionSet, through tools/dataset (the schema and take loading) and the
// capture importers: scale to metres, board pose to the world frame, resample to 30 fps, state
// and contact labels per frame, the visitor track sampled at each frame.
#pragma once

#include <string>

#include "core/result.hpp"
#include "dataset/dataset.hpp"
#include "mgc/motion_set.hpp"

namespace kiosk::mgc {

inline constexpr double kMotionFps = 30.0;

Result<MotionSet> import_dataset(const dataset::Dataset& dataset);
Result<MotionSet> import_dataset_file(const std::string& path);

}  // namespace kiosk::mgc
