// The calibration test pattern: what the operator projects while aligning the projector with
// the printed board. The board outline, a 10 cm grid over the board, registration marks (ring +
// cross) centred on the 4 corners and labelled, a centre cross, and the outline of the part of
// the wall the projector image covers (the image corners taken back through the homography).
#pragma once

#include "render/overlay_batch.hpp"
#include "render/projection.hpp"
#include "render/text.hpp"

namespace kiosk::render {

void draw_test_pattern(OverlayBatch& batch, TextRenderer& text, const BoardGeometry& board,
                       const Homography& homography, int width_px, int height_px);

}  // namespace kiosk::render
