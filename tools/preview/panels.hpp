// CPU-side finishing of a frame: panels rendered one after another are copied side by side
// into one image (--variant all), and the visitor is drawn as a floor marker (the renderer
// has no visitor overlay: the appliance does not show one).
#pragma once

#include <Eigen/Core>

#include "render/image_io/png_image.hpp"

namespace kiosk::preview {

// Copies `panel` into `frame` with its left edge at column x0 (same height).
void blit_panel(const render::Image& panel, render::Image& frame, int x0);

// A cyan ring with a dark outline, centred on pixel `at` (the visitor's feet on the floor
// line of the wall projection), `radius_px` across.
void draw_visitor_marker(render::Image& image, const Eigen::Vector2d& at, double radius_px);

}  // namespace kiosk::preview
