#include "render/test_pattern.hpp"

#include <cmath>

namespace kiosk::render {
namespace {

const char* kLabels[4] = {"LL", "LR", "UR", "UL"};

void registration_mark(OverlayBatch& batch, const Eigen::Vector2f& c, Rgba colour) {
  constexpr float r = 0.05f, w = 0.004f;
  batch.disc(c, r, colour, 1.0f - 2.0f * w / r);
  batch.line(c - Eigen::Vector2f(1.5f * r, 0), c + Eigen::Vector2f(1.5f * r, 0), w, colour);
  batch.line(c - Eigen::Vector2f(0, 1.5f * r), c + Eigen::Vector2f(0, 1.5f * r), w, colour);
  batch.disc(c, 0.006f, colour);
}

}  // namespace

void draw_test_pattern(OverlayBatch& batch, TextRenderer& text, const BoardGeometry& board, const Homography& h,
                       int width_px, int height_px) {
  const Rgba white{1, 1, 1, 1}, grid{0.35f, 0.75f, 1.0f, 0.55f}, cover{1.0f, 0.4f, 0.8f, 1.0f};
  const auto corners = board.corners_wall_m();
  const Eigen::Vector2f lo = corners[0].cast<float>(), hi = corners[2].cast<float>();
  for (double x = 0.1; x < board.width_m - 1e-6; x += 0.1)  // 3 mm: 1.6 px at 1080p
    batch.line(Eigen::Vector2f(lo.x() + static_cast<float>(x), lo.y()),
               Eigen::Vector2f(lo.x() + static_cast<float>(x), hi.y()), 0.003f, grid);
  for (double y = 0.1; y < board.height_m - 1e-6; y += 0.1)
    batch.line(Eigen::Vector2f(lo.x(), lo.y() + static_cast<float>(y)),
               Eigen::Vector2f(hi.x(), lo.y() + static_cast<float>(y)), 0.003f, grid);
  batch.frame(lo, hi, 0.008f, white);
  const Eigen::Vector2f centre = (lo + hi) / 2;
  batch.line(centre - Eigen::Vector2f(0.08f, 0), centre + Eigen::Vector2f(0.08f, 0), 0.004f, white);
  batch.line(centre - Eigen::Vector2f(0, 0.08f), centre + Eigen::Vector2f(0, 0.08f), 0.004f, white);
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector2f c = corners[i].cast<float>();
    registration_mark(batch, c, white);
    const Eigen::Vector2f inward = (centre - c).cwiseSign() * 0.075f;
    text.draw(batch, kLabels[i], c + inward - Eigen::Vector2f(0, 0.015f), 0.04f, TextAlign::kCentre, white);
  }
  // The projector's own frame, inset by 4 px so that it stays visible.
  const Eigen::Vector2d px[4] = {{4, height_px - 4.0}, {width_px - 4.0, height_px - 4.0}, {width_px - 4.0, 4}, {4, 4}};
  for (int i = 0; i < 4; ++i)
    batch.line(h.to_wall(px[i]).cast<float>(), h.to_wall(px[(i + 1) % 4]).cast<float>(), 0.006f, cover);
  text.draw(batch, "test pattern / テストパターン", Eigen::Vector2f(centre.x(), lo.y() - 0.12f), 0.05f,
            TextAlign::kCentre, white);
}

}  // namespace kiosk::render
