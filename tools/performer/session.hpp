// The whole synthetic capture session: one performer (same skeleton in every take), N takes,
// the explain-state lengths drawn so that the default 15 takes hold 12,450 frames at 30 fps
// like the paper's recording, and the files a capture session delivers: per take the guide's
// BVH (centimetres, y up, in a capture frame rotated and shifted from the world so that the
// dataset's board pose is exercised), the visitor's CSV track and an Anvil annotation, plus
// one dataset.toml.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/result.hpp"
#include "dataset/dataset.hpp"
#include "performer/body.hpp"
#include "performer/script.hpp"

namespace kiosk::performer {

struct SessionOptions {
  std::string out_dir;
  std::uint64_t seed = 1;
  int takes = 15;
  double fps = 30;
  int explain_frames_total = 12450;  // scaled with takes / 15
  int threads = 2;
  // Told after each take is written (from the worker threads, one at a time): performer's
  // progress line on a terminal. May be empty.
  std::function<void(int done, int total)> on_take;
};

struct SessionSummary {
  int takes = 0;
  long frames = 0;
  long explain_frames_planned = 0;
  int far_reaches = 0, far_reaches_with_step = 0;
};

// What the session will perform: one body, one request per take (deterministic for a seed).
struct SessionScript {
  Body body;
  std::vector<TakeRequest> takes;
};
SessionScript script_session(const SessionOptions& options);

// The capture frame of the synthetic session and its board (DESIGN.md §5 default board).
dataset::BoardPose session_board_pose();

Result<SessionSummary> write_session(const SessionOptions& options);

}  // namespace kiosk::performer
