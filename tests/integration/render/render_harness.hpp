// Test plumbing for the GL tests: an offscreen display + renderer of the test human, one call
// to render a frame and read it back, and the golden-image check.
//
// Golden images live in tests/data/golden/<name>.png. Regenerate them on purpose with
//   KIOSK_UPDATE_GOLDEN=1 ctest --test-dir <build> -R render_gl_test
// On a mismatch the test writes <build>/golden-out/<name>.actual.png and .diff.png (differing
// pixels in red) and prints both paths.
#pragma once

#include <memory>
#include <string>

#include "hal/display.hpp"
#include "render/image_io/png_image.hpp"
#include "render/renderer.hpp"
#include "skeleton/skeleton.hpp"

namespace kiosk::render::testing {

struct Harness {
  std::unique_ptr<hal::Display> display;
  std::unique_ptr<Renderer> renderer;
  Skeleton skeleton;

  // Opens a width x height offscreen display and a renderer with `config` (the default stage
  // calibration at 1920x1080 when left as is). Returns an error message, empty on success.
  std::string open(int width_px, int height_px, const RendererConfig& config = {});
  Result<Image> render(const RenderFrame& frame);
};

// Compares `actual` with tests/data/golden/<name>.png: fails when more than
// max_differing_fraction of the pixels differ by more than channel_tolerance in some channel.
void expect_matches_golden(const std::string& name, const Image& actual, int channel_tolerance = 40,
                           double max_differing_fraction = 0.004);

// Counts pixels whose brightest channel exceeds `level` inside [x0, x1) x [y0, y1).
int count_lit(const Image& image, int x0, int y0, int x1, int y1, int level = 128);

}  // namespace kiosk::render::testing
