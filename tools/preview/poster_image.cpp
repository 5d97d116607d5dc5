#include "poster_image.hpp"

#include <cstdint>
#include <vector>

namespace kiosk::preview {
namespace {

// 2x2 box filter (an odd last row or column is dropped).
render::Image halve(const render::Image& in) {
  render::Image out{in.width / 2, in.height / 2, {}};
  out.rgba.resize(static_cast<std::size_t>(out.width) * out.height * 4);
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x)
      for (int c = 0; c < 4; ++c) {
        auto at = [&](int dx, int dy) {
          return int(in.rgba[((static_cast<std::size_t>(2 * y + dy) * in.width) + 2 * x + dx) * 4 + c]);
        };
        out.rgba[(static_cast<std::size_t>(y) * out.width + x) * 4 + c] =
            static_cast<std::uint8_t>((at(0, 0) + at(1, 0) + at(0, 1) + at(1, 1) + 2) / 4);
      }
  return out;
}

}  // namespace

render::Image placeholder_poster() {
  render::Image img{600, 450, std::vector<std::uint8_t>(600 * 450 * 4, 255)};
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      std::uint8_t* p = &img.rgba[(static_cast<std::size_t>(y) * img.width + x) * 4];
      const bool grid = x % 50 == 0 || y % 50 == 0;
      p[0] = grid ? 190 : 232, p[1] = grid ? 195 : 228, p[2] = grid ? 205 : 215;
    }
  return img;
}

Result<render::Image> load_poster(const std::string& path, int max_width_px) {
  auto img = render::read_png(path);
  if (!img) return img.error();
  while (img->width > max_width_px && img->width >= 4 && img->height >= 4) *img = halve(*img);
  return img;
}

Result<render::Image> poster_or_placeholder(const std::string& path, int max_width_px) {
  if (path.empty()) return placeholder_poster();
  return load_poster(path, max_width_px);
}

}  // namespace kiosk::preview
