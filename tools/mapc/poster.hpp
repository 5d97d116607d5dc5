// The printed wall map, drawn with cairo at the board's true size: buildings, paths, the
// destinations with labels in English and Japanese (Noto Sans CJK), "you are here", a north
// arrow, the title, the attribution and the registration marks at the board positions stored
// in the blob (REGM), so that what is printed and what the guide points at agree.
//
// PNG: width_px = round(width_m / 0.0254 × dpi), likewise the height. PDF: vector, in points.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "core/result.hpp"
#include "mapc/compile.hpp"
#include "mapc/map_source.hpp"

namespace kiosk::mapsrc {

struct PosterOptions {
  std::string path;    // ends in .png or .pdf
  double dpi = 150.0;  // PNG only
};

// Pixel size of a PNG poster of this board at this DPI.
struct PixelSize {
  int width = 0;
  int height = 0;
};
PixelSize poster_pixels(const BoardGeometry& board, double dpi);

// The poster file's bytes (PNG or PDF by the path's ending), for staging with the other outputs.
Result<std::vector<std::byte>> render_poster(const MapSource& source, const CompiledMap& compiled,
                                             const PosterOptions& options);
// render_poster, then write_file_atomic.
Status write_poster(const MapSource& source, const CompiledMap& compiled, const PosterOptions& options);

}  // namespace kiosk::mapsrc
