#include "hal/display_kms/mounting.hpp"

#include <cmath>

namespace kiosk::hal::kms {

bool needs_blit(const Mounting& mounting) { return mounting.rotation != Rotation::k0 || mounting.mirror; }

DisplaySize logical_size(const Mounting& mounting, DisplaySize scanout) {
  const bool quarter = mounting.rotation == Rotation::k90 || mounting.rotation == Rotation::k270;
  return quarter ? DisplaySize{scanout.height_px, scanout.width_px} : scanout;
}

Point logical_from_scanout(const Mounting& mounting, Point scanout) {
  // Undo the mirror first (it was applied last), then the clockwise rotation.
  const Point p{mounting.mirror ? 1.0f - scanout.x : scanout.x, scanout.y};
  switch (mounting.rotation) {
    case Rotation::k0:
      return p;
    case Rotation::k90:
      return {p.y, 1.0f - p.x};  // logical top-left shows at top-right
    case Rotation::k180:
      return {1.0f - p.x, 1.0f - p.y};
    case Rotation::k270:
      return {1.0f - p.y, p.x};  // logical top-left shows at bottom-left
  }
  return p;
}

Pixel logical_pixel_from_scanout(const Mounting& mounting, DisplaySize scanout, Pixel at) {
  const DisplaySize logical = logical_size(mounting, scanout);
  const Point s{(static_cast<float>(at.x_px) + 0.5f) / static_cast<float>(scanout.width_px),
                (static_cast<float>(at.y_px) + 0.5f) / static_cast<float>(scanout.height_px)};
  const Point l = logical_from_scanout(mounting, s);
  return {static_cast<int>(std::floor(l.x * static_cast<float>(logical.width_px))),
          static_cast<int>(std::floor(l.y * static_cast<float>(logical.height_px)))};
}

std::array<BlitVertex, 4> blit_quad(const Mounting& mounting) {
  constexpr Point kCorners[4] = {{0, 0}, {0, 1}, {1, 0}, {1, 1}};
  std::array<BlitVertex, 4> quad{};
  for (int i = 0; i < 4; ++i) {
    const Point s = kCorners[i];
    const Point l = logical_from_scanout(mounting, s);
    // Scanout row 0 is clip y = +1; the FBO's top row is texture t = 1.
    quad[i] = {2.0f * s.x - 1.0f, 1.0f - 2.0f * s.y, l.x, 1.0f - l.y};
  }
  return quad;
}

const char* rotation_name(Rotation rotation) {
  switch (rotation) {
    case Rotation::k0:
      return "0";
    case Rotation::k90:
      return "90";
    case Rotation::k180:
      return "180";
    case Rotation::k270:
      return "270";
  }
  return "?";
}

}  // namespace kiosk::hal::kms
