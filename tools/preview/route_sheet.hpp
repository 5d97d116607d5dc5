// preview --sheet B,B,... : one contact sheet of several routes and visitor positions, to see
// where the guide stands and what its body hides (issue 22). One row per destination and
// visitor (--sheet-visitor X,Z, repeated; default the board's left and right fifths, 1.5 m
// out), each row --sheet-frames frames spread evenly over the ticks the guide traces a leg
// (the first variant's), one panel per variant, each cropped to the label, the board and where
// the guide stands (thumbnails up to 640 px wide); written to DIR/sheet.png. No voice, no video.
#pragma once

#include "options.hpp"

namespace kiosk::preview {

// Returns the process exit status; errors are printed on stderr.
int run_route_sheet(const Options& options);

}  // namespace kiosk::preview
