// What the projector shows during on-site calibration (firmware/calibration/ decides, this
// draws): in projector pixels, a crosshair to be moved onto a printed registration mark, the
// marks placed so far, the name of the mark wanted and the instructions; or, once four marks
// are placed, the check pattern through the new homography on the wall (the board's outline, a
// 10 cm grid and a cross with its name on each mark, which must land on the printed ones); or
// a message alone (a recalibration prompt, "saved"). A refusal's reason is drawn in red. The
// text goes below the crosshair when it is in the image's upper half, else above it.
#pragma once

#include <Eigen/Core>
#include <span>
#include <string_view>

#include "render/gpu_types.hpp"
#include "render/overlay_batch.hpp"
#include "render/projection.hpp"
#include "render/text.hpp"

namespace kiosk::render {

struct CalibrationMarkView {
  Eigen::Vector2d wall_m = Eigen::Vector2d::Zero();  // where the mark is printed
  std::string_view name;                             // "A lower-left"
};

struct CalibrationScreen {
  enum class Mode { kCrosshair, kCheck, kMessage };
  Mode mode = Mode::kMessage;
  // kCrosshair: image pixels, x right, y down, origin at the top-left corner.
  Eigen::Vector2d crosshair_px = Eigen::Vector2d::Zero();
  bool horizontal = true;                   // which way up/down move it now (an arrow shows it)
  std::span<const Eigen::Vector2d> placed;  // marks placed so far (small crosses)
  // kCheck: the marks drawn on the wall through the renderer's (candidate) homography.
  std::span<const CalibrationMarkView> marks;
  std::string_view title;                   // large, at the top
  std::span<const std::string_view> lines;  // instructions under it
  std::string_view error;                   // red, under the lines; empty: none
};

// (x, y-down pixels) of an image of width x height -> clip space: the pixel layer's matrix. The
// layer is drawn with y up (pixel_layer_point), so that text stands upright.
glm::mat4 pixel_layer_to_clip(int width_px, int height_px);
Eigen::Vector2f pixel_layer_point(const Eigen::Vector2d& px, int height_px);

// The crosshair, the placed marks and the text, in pixel-layer coordinates.
void draw_calibration_pixels(OverlayBatch& batch, TextRenderer& text, const CalibrationScreen& screen, int width_px,
                             int height_px);
// kCheck's wall part: outline, grid and the named marks, in wall metres.
void draw_check_pattern(OverlayBatch& batch, TextRenderer& text, const BoardGeometry& board,
                        std::span<const CalibrationMarkView> marks);

}  // namespace kiosk::render
