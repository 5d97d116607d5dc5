// The projector's mounting as plain math: which point of the image the renderer drew
// (the logical image, size() of the display) lands on which scanout pixel, and the
// fullscreen quad of the final blit that applies it. Rotation is clockwise on the projector;
// the mirror flips left-right after the rotation (rear projection).
// Coordinates here are normalised, origin top-left, x right, y down, 0..1.
#pragma once

#include <array>

#include "hal/display_kms/kms_display.hpp"

namespace kiosk::hal::kms {

struct Point {
  float x = 0;
  float y = 0;
};

// True when the final blit is needed (anything but rotation 0 without mirror).
bool needs_blit(const Mounting& mounting);

// The logical image size for a scanout (mode) size: width and height swap at 90 and 270.
DisplaySize logical_size(const Mounting& mounting, DisplaySize scanout);

// The logical point shown at a scanout point.
Point logical_from_scanout(const Mounting& mounting, Point scanout);

// The logical pixel shown at scanout pixel (x_px, y_px), by pixel centres.
struct Pixel {
  int x_px = 0;
  int y_px = 0;
};
Pixel logical_pixel_from_scanout(const Mounting& mounting, DisplaySize scanout, Pixel at);

// The blit's triangle strip: per corner clip-space x, y and the texture's s, t (GL's origin
// bottom-left, as the renderer's FBO holds the logical image). Corners in strip order:
// scanout top-left, bottom-left, top-right, bottom-right.
struct BlitVertex {
  float clip_x, clip_y, s, t;
};
std::array<BlitVertex, 4> blit_quad(const Mounting& mounting);

// "rotation 90, mirrored" for logs.
const char* rotation_name(Rotation rotation);

}  // namespace kiosk::hal::kms
