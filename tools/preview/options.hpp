// The preview's command line: a BVH clip (--bvh) or a planned route explanation (--motion,
// --map, --from, --to), and what both share (size, frame step, output folder, poster).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "clip_stage.hpp"
#include "cli/cli.hpp"
#include "core/result.hpp"
#include "planner/variant.hpp"

namespace kiosk::preview {

struct Options {
  // Shared.
  std::string out, poster;
  int width = 960, height = 540, every = 1, max_frames = 0;
  // --bvh mode.
  std::string bvh;
  StageOptions stage;
  // Route mode.
  std::string motion, map, from = "here", to;
  std::optional<Eigen::Vector2f> visitor_xz;                        // default: board centre, 1.5 m out
  std::vector<planner::Variant> variants{planner::Variant::kFull};  // "all": the three, paper order
  std::string voice = "en-us";  // espeak-ng voice of the legs' English; "none": silent
  int rate_wpm = 160;

  bool route_mode() const { return bvh.empty(); }
};

// Declares the preview's options on the shared parser (numbers strict, with their ranges).
void declare_options(cli::Parser& cli, Options& options);

// After parsing: the two modes' options not mixed, a route's --motion, --map and --to given.
Status check_modes(const cli::Parser& cli, const Options& options);

}  // namespace kiosk::preview
