#include "poster_image.hpp"

#include <cstdint>
#include <vector>

namespace kiosk::preview {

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
  return render::read_png_at_most(path, max_width_px);
}

Result<render::Image> poster_or_placeholder(const std::string& path, int max_width_px) {
  if (path.empty()) return placeholder_poster();
  return load_poster(path, max_width_px);
}

}  // namespace kiosk::preview
