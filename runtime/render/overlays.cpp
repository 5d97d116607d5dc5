#include "render/overlays.hpp"

#include <algorithm>
#include <cmath>

namespace kiosk::render {
namespace {

Eigen::Vector2f xy(const Eigen::Vector3f& p) { return p.head<2>(); }

float polyline_length(std::span<const Eigen::Vector3f> p) {
  float total = 0;
  for (std::size_t i = 1; i < p.size(); ++i) total += (xy(p[i]) - xy(p[i - 1])).norm();
  return total;
}

// Draws the polyline up to `fraction` of its length with round joins and caps.
void draw_polyline(OverlayBatch& batch, std::span<const Eigen::Vector3f> p, float fraction, float width_m, Rgba colour,
                   bool round) {
  if (p.size() < 2 || fraction <= 0) return;
  float remaining = std::clamp(fraction, 0.0f, 1.0f) * polyline_length(p);
  if (round) batch.disc(xy(p[0]), 0.5f * width_m, colour);
  for (std::size_t i = 1; i < p.size() && remaining > 0; ++i) {
    const Eigen::Vector2f a = xy(p[i - 1]), b = xy(p[i]);
    const float length = (b - a).norm();
    const float t = length > 0 ? std::min(1.0f, remaining / length) : 1.0f;
    const Eigen::Vector2f end = a + (b - a) * t;
    batch.line(a, end, width_m, colour);
    if (round) batch.disc(end, 0.5f * width_m, colour);
    remaining -= length;
  }
}

void draw_marker(OverlayBatch& batch, TextRenderer& text, const Marker& m, const OverlayLayout& layout,
                 const OverlayStyle& style) {
  const Eigen::Vector2f c = xy(m.position_world);
  const float r = style.marker_radius_m;
  const Rgba white{1, 1, 1, 1};
  if (m.kind == MarkerKind::kYouAreHere) {
    batch.disc(c, r * 1.45f, white, 0.78f);
    batch.disc(c, r, style.you_are_here);
  } else {
    batch.disc(c, r * 1.45f, style.destination, 0.62f);
    batch.disc(c, r * 0.55f, style.destination);
  }
  if (!m.label.empty()) {
    const float em = layout.marker_label_em_m;
    const TextMetrics size = text.prepare(m.label, em);
    const Eigen::Vector2f at = c + Eigen::Vector2f(r * 1.8f, -0.35f * em);
    batch.rect(at + Eigen::Vector2f(-0.2f * em, -0.3f * em), at + Eigen::Vector2f(size.width_m + 0.2f * em, 0.95f * em),
               style.panel);
    text.draw(batch, m.label, at, em, TextAlign::kLeft, white);
  }
}

void draw_list(OverlayBatch& batch, TextRenderer& text, const DestinationList& list, const OverlayLayout& layout,
               const OverlayStyle& style) {
  const float row = layout.list_row_m, em = 0.55f * row;
  const Eigen::Vector2f top_left = layout.list_top_left_wall_m;
  const int title_rows = list.title.empty() ? 0 : 1;
  const float height = row * (static_cast<float>(list.items.size()) + title_rows) + 0.3f * row;
  batch.rect(top_left - Eigen::Vector2f(0, height), top_left + Eigen::Vector2f(layout.list_width_m, 0), style.panel);
  float y = top_left.y() - 0.15f * row;
  const float x = top_left.x() + 0.35f * em;
  if (title_rows) {
    text.draw(batch, list.title, Eigen::Vector2f(x, y - 0.7f * row), em * 0.9f, TextAlign::kLeft, style.highlight);
    y -= row;
  }
  for (std::size_t i = 0; i < list.items.size(); ++i) {
    const bool lit = static_cast<int>(i) == list.highlighted;
    if (lit)
      batch.rect(Eigen::Vector2f(top_left.x() + 0.08f * row, y - row + 0.06f * row),
                 Eigen::Vector2f(top_left.x() + layout.list_width_m - 0.08f * row, y - 0.06f * row), style.highlight);
    text.draw(batch, list.items[i], Eigen::Vector2f(x, y - 0.68f * row), em, TextAlign::kLeft,
              lit ? style.highlight_text : style.text);
    y -= row;
  }
}

void draw_subtitles(OverlayBatch& batch, TextRenderer& text, const Subtitles& s, const OverlayLayout& layout,
                    const OverlayStyle& style) {
  const float em = layout.subtitle_em_m;
  Eigen::Vector2f at = layout.subtitle_centre_wall_m;
  for (std::string_view line : {s.english, s.japanese}) {
    if (line.empty()) continue;
    const TextMetrics size = text.prepare(line, em);
    batch.rect(at + Eigen::Vector2f(-0.5f * size.width_m - 0.3f * em, -0.32f * em),
               at + Eigen::Vector2f(0.5f * size.width_m + 0.3f * em, 0.98f * em), style.panel);
    text.draw(batch, line, at, em, TextAlign::kCentre, style.text);
    at.y() -= 1.45f * em;
  }
}

}  // namespace

OverlayLayout default_overlay_layout(const BoardGeometry& board) {
  OverlayLayout l;
  const Eigen::Vector2f ll = board.lower_left_wall_m.cast<float>();
  l.list_top_left_wall_m =
      Eigen::Vector2f(ll.x() - 0.08f - l.list_width_m, ll.y() + static_cast<float>(board.height_m));
  l.subtitle_centre_wall_m = Eigen::Vector2f(ll.x() + 0.5f * static_cast<float>(board.width_m), ll.y() - 0.10f);
  return l;
}

Eigen::Vector2f polyline_point_at(std::span<const Eigen::Vector3f> p, float fraction) {
  if (p.empty()) return Eigen::Vector2f::Zero();
  float remaining = std::clamp(fraction, 0.0f, 1.0f) * polyline_length(p);
  for (std::size_t i = 1; i < p.size(); ++i) {
    const float length = (xy(p[i]) - xy(p[i - 1])).norm();
    if (remaining <= length && length > 0) return xy(p[i - 1]) + (xy(p[i]) - xy(p[i - 1])) * (remaining / length);
    remaining -= length;
  }
  return xy(p.back());
}

void draw_route_layer(OverlayBatch& batch, TextRenderer& text, const OverlayScene& scene, const OverlayLayout& layout,
                      const OverlayStyle& style) {
  draw_polyline(batch, scene.route_world, 1.0f, style.route_width_m * 0.8f, style.route_faint, false);
  const RouteLeg& leg = scene.current_leg;
  draw_polyline(batch, leg.polyline_world, leg.reveal_fraction, style.route_width_m, style.route, true);
  for (const Marker& m : scene.markers) draw_marker(batch, text, m, layout, style);
  if (scene.glow.visible) {
    Rgba c = style.glow;
    c.a *= std::clamp(scene.glow.strength, 0.0f, 1.0f);
    batch.glow(xy(scene.glow.position_world), style.glow_radius_m, c);
  }
}

void draw_ui_layer(OverlayBatch& batch, TextRenderer& text, const OverlayScene& scene, const OverlayLayout& layout,
                   const OverlayStyle& style) {
  if (!scene.list.items.empty()) draw_list(batch, text, scene.list, layout, style);
  draw_subtitles(batch, text, scene.subtitles, layout, style);
}

}  // namespace kiosk::render
