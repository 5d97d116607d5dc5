// preview --bvh: a capture clip (read through tools/capture) played as the projected guide
// beside the wall map; the pointing fingertip leaves a trail on the wall and glows while it is
// within 15 cm of it. The first step of issue 7's preview, kept for looking at raw captures.
#pragma once

#include "options.hpp"

namespace kiosk::preview {

// Returns the process exit status; errors are printed on stderr.
int run_bvh_preview(const Options& options);

}  // namespace kiosk::preview
