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
  // The body over the board (render::BodyOverBoardStyle): "solid", "light" or "outline".
  std::string body_over_board = "solid";
  bool route_over_body = false;
  // Sheet mode (--sheet): one row per destination and visitor, `sheet_frames` trace frames each.
  std::vector<std::string> sheet_to;
  std::vector<Eigen::Vector2f> sheet_visitors_xz;  // default: the board's left and right fifths, 1.5 m out
  int sheet_frames = 4;

  bool route_mode() const { return bvh.empty(); }
  bool sheet_mode() const { return !sheet_to.empty(); }
};

// Declares the preview's options on the shared parser (numbers strict, with their ranges).
void declare_options(cli::Parser& cli, Options& options);

// After parsing: the modes' options not mixed, a route's --motion, --map and --to (or --sheet)
// given.
Status check_modes(const cli::Parser& cli, const Options& options);

}  // namespace kiosk::preview
