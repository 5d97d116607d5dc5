#include "render_harness.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "hal/display_offscreen/offscreen_display.hpp"
#include "human_figure.hpp"

namespace kiosk::render::testing {

std::string Harness::open(int width_px, int height_px, const RendererConfig& config) {
  auto d = hal::open_offscreen_display({width_px, height_px, hal::EglPlatform::kSurfaceless});
  if (!d) return d.error().message;
  display = std::move(*d);
  if (Status s = display->begin_frame(); !s) return s.error().message;
  skeleton = make_test_human();
  auto r = Renderer::create(skeleton, config);
  if (!r) return r.error().message;
  renderer = std::move(*r);
  return {};
}

Result<Image> Harness::render(const RenderFrame& frame) {
  if (Status s = display->begin_frame(); !s) return s.error();
  const auto size = display->size();
  if (Status s = renderer->render(frame, {display->framebuffer(), size.width_px, size.height_px}); !s) return s.error();
  if (Status s = display->present(); !s) return s.error();
  Image image;
  image.width = size.width_px;
  image.height = size.height_px;
  image.rgba.resize(static_cast<std::size_t>(image.width) * image.height * 4);
  if (Status s = display->read_pixels(image.rgba); !s) return s.error();
  return image;
}

void expect_matches_golden(const std::string& name, const Image& actual, int tolerance, double max_fraction) {
  const std::string golden = std::string(KIOSK_TEST_DATA_DIR) + "/golden/" + name + ".png";
  const char* update = std::getenv("KIOSK_UPDATE_GOLDEN");
  if (update != nullptr && std::string(update) == "1") {
    Status s = write_png(golden, actual);
    ASSERT_TRUE(s) << s.error().message;
    std::printf("golden image updated: %s\n", golden.c_str());
    return;
  }
  auto expected = read_png(golden);
  ASSERT_TRUE(expected) << expected.error().message << " (create it with KIOSK_UPDATE_GOLDEN=1)";
  auto diff = compare_images(*expected, actual, tolerance);
  ASSERT_TRUE(diff) << name << ": " << diff.error().message;
  const int allowed = static_cast<int>(max_fraction * actual.width * actual.height);
  if (diff->differing_pixels <= allowed) return;
  const std::string dir = std::string(KIOSK_BUILD_DIR) + "/golden-out";
  std::filesystem::create_directories(dir);
  const std::string actual_path = dir + "/" + name + ".actual.png";
  const std::string diff_path = dir + "/" + name + ".diff.png";
  (void)write_png(actual_path, actual);
  (void)write_png(diff_path, diff->visual);
  ADD_FAILURE() << name << ": " << diff->differing_pixels << " pixels differ by more than " << tolerance << " (allowed "
                << allowed << ", max delta " << diff->max_channel_delta << ")\n  expected: " << golden
                << "\n  actual:   " << actual_path << "\n  diff:     " << diff_path
                << "\n  if the change is intended: KIOSK_UPDATE_GOLDEN=1 ctest -R render_gl_test";
}

int count_lit(const Image& image, int x0, int y0, int x1, int y1, int level) {
  int n = 0;
  x0 = std::max(x0, 0), y0 = std::max(y0, 0);
  x1 = std::min(x1, image.width), y1 = std::min(y1, image.height);
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const std::uint8_t* p = &image.rgba[(static_cast<std::size_t>(y) * image.width + x) * 4];
      if (std::max({p[0], p[1], p[2]}) > level) ++n;
    }
  return n;
}

}  // namespace kiosk::render::testing
