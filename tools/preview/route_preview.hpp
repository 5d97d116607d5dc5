// preview --motion M --map P --from A --to B: the planned route explanation rendered as the
// projected guide over the map poster, one panel per variant (side by side for --variant all),
// to DIR/frame_NNNNN.png, DIR/contact.png and DIR/preview.mp4 (ffmpeg, when installed).
#pragma once

#include "options.hpp"

namespace kiosk::preview {

// Returns the process exit status; errors are printed on stderr.
int run_route_preview(const Options& options);

}  // namespace kiosk::preview
