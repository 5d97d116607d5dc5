#include "panels.hpp"

#include <algorithm>
#include <cmath>

namespace kiosk::preview {

void blit_panel(const render::Image& panel, render::Image& frame, int x0) {
  const int w = std::min(panel.width, frame.width - x0), h = std::min(panel.height, frame.height);
  if (w <= 0) return;
  for (int y = 0; y < h; ++y)
    std::copy_n(&panel.rgba[static_cast<std::size_t>(y) * panel.width * 4], w * 4,
                &frame.rgba[(static_cast<std::size_t>(y) * frame.width + x0) * 4]);
}

void draw_visitor_marker(render::Image& image, const Eigen::Vector2d& at, double radius_px) {
  const double r = std::max(2.0, radius_px), edge = std::max(1.0, r * 0.25);
  const int x0 = static_cast<int>(std::floor(at.x() - r - 1)), x1 = static_cast<int>(std::ceil(at.x() + r + 1));
  const int y0 = static_cast<int>(std::floor(at.y() - r - 1)), y1 = static_cast<int>(std::ceil(at.y() + r + 1));
  for (int y = std::max(0, y0); y <= std::min(image.height - 1, y1); ++y)
    for (int x = std::max(0, x0); x <= std::min(image.width - 1, x1); ++x) {
      const double d = std::hypot(x + 0.5 - at.x(), y + 0.5 - at.y());
      if (d > r) continue;
      const bool rim = d > r - edge;
      std::uint8_t* p = &image.rgba[(static_cast<std::size_t>(y) * image.width + x) * 4];
      p[0] = rim ? 10 : 40, p[1] = rim ? 30 : 210, p[2] = rim ? 50 : 235, p[3] = 255;
    }
}

void crop_panels(const render::Image& frame, int panels, int panel_width, PixelRect r, render::Image& out) {
  r.x0 = std::clamp(r.x0, 0, panel_width), r.x1 = std::clamp(r.x1, r.x0, panel_width);
  r.y0 = std::clamp(r.y0, 0, frame.height), r.y1 = std::clamp(r.y1, r.y0, frame.height);
  const int w = r.x1 - r.x0, h = r.y1 - r.y0;
  out.width = w * panels, out.height = h;
  out.rgba.assign(static_cast<std::size_t>(out.width) * h * 4, 0);
  for (int p = 0; p < panels; ++p)
    for (int y = 0; y < h; ++y)
      std::copy_n(&frame.rgba[(static_cast<std::size_t>(r.y0 + y) * frame.width + p * panel_width + r.x0) * 4], w * 4,
                  &out.rgba[(static_cast<std::size_t>(y) * out.width + p * w) * 4]);
}

}  // namespace kiosk::preview
