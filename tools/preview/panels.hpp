// CPU-side finishing of a frame: panels rendered one after another are copied side by side
// into one image (--variant all), and the visitor is drawn as a floor marker (the renderer
// has no visitor overlay: the appliance does not show one).
#pragma once

#include <Eigen/Core>

#include "render/image_io/png_image.hpp"

namespace kiosk::preview {

// Copies `panel` into `frame` with its left edge at column x0 (same height).
void blit_panel(const render::Image& panel, render::Image& frame, int x0);

// The columns [x0, x1) and rows [y0, y1) (clamped to the panel) of each of `panels` panels
// `panel_width` wide laid side by side in `frame`, again side by side, into `out`.
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};
void crop_panels(const render::Image& frame, int panels, int panel_width, PixelRect rect, render::Image& out);

// A cyan ring with a dark outline, centred on pixel `at` (the visitor's feet on the floor
// line of the wall projection), `radius_px` across.
void draw_visitor_marker(render::Image& image, const Eigen::Vector2d& at, double radius_px);

}  // namespace kiosk::preview
