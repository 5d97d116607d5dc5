// The picture under the guide: tools/mapc's poster PNG, box-filtered down to about what the
// frame can show (the default poster is 4724 x 3543 px: reading it is quick, but uploading and
// mip-mapping it on llvmpipe for a 320 px frame is not), or a plain placeholder board.
#pragma once

#include <string>

#include "core/result.hpp"
#include "render/image_io/png_image.hpp"

namespace kiosk::preview {

// A pale board with a 10 cm grid (600 x 450 px for the 1.2 x 0.9 m board).
render::Image placeholder_poster();

// Reads `path` and halves it while it stays wider than `max_width_px`.
Result<render::Image> load_poster(const std::string& path, int max_width_px);

// `path` when given, else placeholder_poster().
Result<render::Image> poster_or_placeholder(const std::string& path, int max_width_px);

}  // namespace kiosk::preview
