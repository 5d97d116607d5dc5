#include "render/calibration_screen.hpp"

namespace kiosk::render {
namespace {

const Rgba kWhite{1, 1, 1, 1}, kYellow{1.0f, 0.85f, 0.2f, 1}, kGreen{0.3f, 1.0f, 0.45f, 1}, kRed{1.0f, 0.3f, 0.3f, 1},
    kGrid{0.35f, 0.75f, 1.0f, 0.55f};

void cross(OverlayBatch& batch, const Eigen::Vector2f& c, float arm, float width, Rgba colour) {
  batch.line(c - Eigen::Vector2f(arm, 0), c + Eigen::Vector2f(arm, 0), width, colour);
  batch.line(c - Eigen::Vector2f(0, arm), c + Eigen::Vector2f(0, arm), width, colour);
}

// The crosshair: thin lines across the whole image through the point (so that it can be found
// from anywhere on the wall), a ring round it and a gap at the centre so the printed mark shows.
void crosshair(OverlayBatch& batch, const Eigen::Vector2f& c, bool horizontal, int width_px, int height_px) {
  const auto w = static_cast<float>(width_px), h = static_cast<float>(height_px);
  const float gap = 6;
  batch.line({0, c.y()}, {c.x() - gap, c.y()}, 1.5f, kYellow);
  batch.line({c.x() + gap, c.y()}, {w, c.y()}, 1.5f, kYellow);
  batch.line({c.x(), 0}, {c.x(), c.y() - gap}, 1.5f, kYellow);
  batch.line({c.x(), c.y() + gap}, {c.x(), h}, 1.5f, kYellow);
  batch.disc(c, 28, kYellow, 1.0f - 2.0f / 28);
  // Arrows on the axis up/down move along now.
  const Eigen::Vector2f axis = horizontal ? Eigen::Vector2f(1, 0) : Eigen::Vector2f(0, 1);
  for (float s : {-1.0f, 1.0f}) {
    const Eigen::Vector2f tip = c + s * 52 * axis, back = c + s * 36 * axis;
    const Eigen::Vector2f side = Eigen::Vector2f(-axis.y(), axis.x()) * 8;
    batch.line(back + side, tip, 3, kGreen);
    batch.line(back - side, tip, 3, kGreen);
  }
}

}  // namespace

glm::mat4 pixel_layer_to_clip(int width_px, int height_px) {
  glm::mat4 m(1.0f);  // x' = 2x/w - 1, y' = 2y/h - 1 (the layer is y-up already)
  m[0][0] = 2.0f / static_cast<float>(width_px);
  m[1][1] = 2.0f / static_cast<float>(height_px);
  m[3][0] = -1.0f;
  m[3][1] = -1.0f;
  return m;
}

Eigen::Vector2f pixel_layer_point(const Eigen::Vector2d& px, int height_px) {
  return Eigen::Vector2f(static_cast<float>(px.x()), static_cast<float>(height_px - px.y()));
}

void draw_calibration_pixels(OverlayBatch& batch, TextRenderer& text, const CalibrationScreen& s, int width_px,
                             int height_px) {
  const auto w = static_cast<float>(width_px), h = static_cast<float>(height_px);
  const float em = h / 22;  // ~25 px at 540 lines, ~49 at 1080
  if (s.mode == CalibrationScreen::Mode::kCrosshair) {
    for (const Eigen::Vector2d& p : s.placed) cross(batch, pixel_layer_point(p, height_px), 14, 2, kGreen);
    crosshair(batch, pixel_layer_point(s.crosshair_px, height_px), s.horizontal, width_px, height_px);
  }
  // The text clear of the crosshair: below it when it is in the upper half, else above; the
  // check pattern's under the board (the upper middle of a default framing).
  const bool crosshair_high = s.crosshair_px.y() < h / 2;
  float y = s.mode == CalibrationScreen::Mode::kMessage ? h * 0.62f
            : s.mode == CalibrationScreen::Mode::kCheck ? h * 0.3f
                                                        : (crosshair_high ? h * 0.38f : h * 0.85f);
  text.draw(batch, s.title, {w / 2, y}, 1.1f * em, TextAlign::kCentre, kWhite);
  y -= 1.5f * em;
  for (std::string_view line : s.lines) {
    text.draw(batch, line, {w / 2, y}, 0.7f * em, TextAlign::kCentre, kWhite);
    y -= 1.0f * em;
  }
  if (!s.error.empty()) text.draw(batch, s.error, {w / 2, y - 0.2f * em}, 0.6f * em, TextAlign::kCentre, kRed);
}

void draw_check_pattern(OverlayBatch& batch, TextRenderer& text, const BoardGeometry& board,
                        std::span<const CalibrationMarkView> marks) {
  const auto corners = board.corners_wall_m();
  const Eigen::Vector2f lo = corners[0].cast<float>(), hi = corners[2].cast<float>();
  for (double x = 0.1; x < board.width_m - 1e-6; x += 0.1)
    batch.line({lo.x() + static_cast<float>(x), lo.y()}, {lo.x() + static_cast<float>(x), hi.y()}, 0.003f, kGrid);
  for (double y = 0.1; y < board.height_m - 1e-6; y += 0.1)
    batch.line({lo.x(), lo.y() + static_cast<float>(y)}, {hi.x(), lo.y() + static_cast<float>(y)}, 0.003f, kGrid);
  batch.frame(lo, hi, 0.006f, kWhite);
  for (const CalibrationMarkView& m : marks) {
    const Eigen::Vector2f c = m.wall_m.cast<float>();
    cross(batch, c, 0.015f, 0.002f, kGreen);
    batch.disc(c, 0.008f, kGreen, 0.75f);
    const float above = c.y() < (lo.y() + hi.y()) / 2 ? 0.03f : -0.045f;
    text.draw(batch, m.name, c + Eigen::Vector2f(0, above), 0.02f, TextAlign::kCentre, kGreen);
  }
}

}  // namespace kiosk::render
