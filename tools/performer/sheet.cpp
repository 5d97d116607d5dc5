// Contact sheet drawing with cairo.
#include "performer/sheet.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace kiosk::performer {
namespace {

struct Window {
  double x0, x1, y0, y1, z0, z1;  // world bounds shown (front: x–y, side: z–y)
};

struct Layout {
  double scale;  // px per metre
  double front_w, side_w, cell_h, label_h = 14;
  Window win;
};

Window bounds(const dataset::Dataset& d, const std::vector<WorldTake>& takes) {
  const auto& b = d.board;
  Window w{-0.2, b.width_m + 0.2, 0.0, b.lower_edge_m + b.height_m + 0.2, -0.15, 0.8};
  for (const auto& t : takes) {
    const int step = std::max(1, t.frames / 200);
    for (int f = 0; f < t.frames; f += step)
      for (int j = 0; j < t.skeleton.joint_count(); ++j) {
        const auto& p = t.at(f, j);
        w.x0 = std::min(w.x0, double(p.x()) - 0.2);
        w.x1 = std::max(w.x1, double(p.x()) + 0.2);
        w.y1 = std::max(w.y1, double(p.y()) + 0.15);
        w.y0 = std::min(w.y0, double(p.y()) - 0.05);
        w.z0 = std::min(w.z0, double(p.z()) - 0.2);
        w.z1 = std::max(w.z1, double(p.z()) + 0.2);
      }
    for (std::size_t f = 0; f < t.visitor.size(); f += 10) {
      w.x0 = std::min(w.x0, t.visitor[f].x() - 0.3);
      w.x1 = std::max(w.x1, t.visitor[f].x() + 0.3);
      w.z1 = std::max(w.z1, t.visitor[f].z() + 0.3);
    }
  }
  // Keep the picture readable when a real capture wanders far: at most 6 m across.
  w.x0 = std::max(w.x0, -3.0);
  w.x1 = std::min(w.x1, 4.5);
  w.z0 = std::max(w.z0, -3.0);
  w.z1 = std::min(w.z1, 4.0);
  return w;
}

// The pointing arm: from the fingertip up to the right shoulder joint (or 7 joints up when the
// dataset does not name the shoulder).
std::set<int> pointing_chain(const WorldTake& t, const dataset::Dataset& d) {
  std::set<int> chain;
  const auto shoulder = t.skeleton.find(d.joint_for("right_shoulder"));
  for (int j = t.fingertip, n = 0; j > 0 && n < 8; j = t.skeleton.parents[j], ++n) {
    chain.insert(j);
    if (shoulder ? j == *shoulder : n == 6) break;
  }
  return chain;
}

void draw_board(cairo_t* cr, const dataset::Dataset& d, const Layout& L, bool front) {
  const auto& b = d.board;
  auto X = [&](double x) { return (x - (front ? L.win.x0 : L.win.z0)) * L.scale; };
  auto Y = [&](double y) { return L.cell_h - (y - L.win.y0) * L.scale; };
  cairo_set_line_width(cr, 1);
  cairo_set_source_rgb(cr, 0.55, 0.55, 0.55);
  cairo_move_to(cr, 0, Y(0));
  cairo_line_to(cr, front ? L.front_w : L.side_w, Y(0));  // floor
  cairo_stroke(cr);
  if (front) {
    cairo_rectangle(cr, X(0), Y(b.lower_edge_m + b.height_m), b.width_m * L.scale, b.height_m * L.scale);
    cairo_set_source_rgb(cr, 0.93, 0.90, 0.78);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0.45, 0.4, 0.3);
    cairo_stroke(cr);
  } else {
    cairo_set_source_rgb(cr, 0.7, 0.7, 0.7);
    cairo_move_to(cr, X(0), Y(0));
    cairo_line_to(cr, X(0), Y(L.win.y1));  // wall
    cairo_stroke(cr);
    cairo_set_line_width(cr, 3);
    cairo_set_source_rgb(cr, 0.45, 0.4, 0.3);
    cairo_move_to(cr, X(0), Y(b.lower_edge_m));
    cairo_line_to(cr, X(0), Y(b.lower_edge_m + b.height_m));  // board edge-on
    cairo_stroke(cr);
  }
}

void draw_figure(cairo_t* cr, const WorldTake& t, int f, const std::set<int>& chain, const Layout& L, bool front) {
  auto X = [&](const Eigen::Vector3f& p) {
    return ((front ? p.x() : p.z()) - (front ? L.win.x0 : L.win.z0)) * L.scale;
  };
  auto Y = [&](const Eigen::Vector3f& p) { return L.cell_h - (p.y() - L.win.y0) * L.scale; };
  // Visitor: a grey pole figure.
  if (!t.visitor.empty()) {
    const Eigen::Vector3f v = t.visitor[static_cast<std::size_t>(f)].cast<float>();
    Eigen::Vector3f foot = v, head = v;
    foot.y() = 0;
    head.y() = 1.6f;
    cairo_set_source_rgb(cr, 0.6, 0.6, 0.65);
    cairo_set_line_width(cr, 3);
    cairo_move_to(cr, X(foot), Y(foot));
    cairo_line_to(cr, X(head), Y(head));
    cairo_stroke(cr);
    cairo_arc(cr, X(head), Y(head) - 0.1 * L.scale, 0.1 * L.scale, 0, 2 * M_PI);
    cairo_fill(cr);
  }
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  for (int j = 1; j < t.skeleton.joint_count(); ++j) {
    const int p = t.skeleton.parents[j];
    if (p < 0) continue;
    const bool red = chain.count(j) > 0;
    const bool leftish = t.skeleton.names[j].find("Left") != std::string::npos ||
                         t.skeleton.names[j].find("_L") != std::string::npos || t.skeleton.names[j].rfind("L", 0) == 0;
    if (red) cairo_set_source_rgb(cr, 0.85, 0.15, 0.1);
    else if (leftish) cairo_set_source_rgb(cr, 0.2, 0.35, 0.75);
    else cairo_set_source_rgb(cr, 0.15, 0.15, 0.15);
    cairo_set_line_width(cr, red ? 2.0 : 1.6);
    cairo_move_to(cr, X(t.at(f, p)), Y(t.at(f, p)));
    cairo_line_to(cr, X(t.at(f, j)), Y(t.at(f, j)));
    cairo_stroke(cr);
  }
  // Head: a circle around the topmost non-end joint chain's head (the highest joint).
  int top = 0;
  for (int j = 0; j < t.skeleton.joint_count(); ++j)
    if (t.at(f, j).y() > t.at(f, top).y() && !chain.count(j)) top = j;
  const int hp = t.skeleton.parents[top] >= 0 ? t.skeleton.parents[top] : top;
  const Eigen::Vector3f c = 0.5f * (t.at(f, top) + t.at(f, hp));
  cairo_set_source_rgb(cr, 0.15, 0.15, 0.15);
  cairo_set_line_width(cr, 1.4);
  cairo_arc(cr, X(c), Y(c), 0.095 * L.scale, 0, 2 * M_PI);
  cairo_stroke(cr);
  const Eigen::Vector3f tip = t.at(f, t.fingertip);
  cairo_arc(cr, X(tip), Y(tip), 2.6, 0, 2 * M_PI);
  cairo_set_source_rgb(cr, 0.9, 0.1, 0.1);
  if (t.contact[static_cast<std::size_t>(f)]) cairo_fill(cr);
  else {
    cairo_set_line_width(cr, 1);
    cairo_stroke(cr);
  }
}

void draw_cell(cairo_t* cr, const dataset::Dataset& d, const WorldTake& t, int f, const Layout& L) {
  const auto chain = pointing_chain(t, d);
  for (bool front : {true, false}) {
    cairo_save(cr);
    if (!front) cairo_translate(cr, L.front_w, 0);
    cairo_rectangle(cr, 0, 0, front ? L.front_w : L.side_w, L.cell_h);
    cairo_clip(cr);
    draw_board(cr, d, L, front);
    draw_figure(cr, t, f, chain, L, front);
    cairo_restore(cr);
  }
  cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
  cairo_set_font_size(cr, 10);
  char label[160];
  std::snprintf(label, sizeof label, "%s  f%d  %.1fs  %s", t.name.c_str(), f, f / t.fps,
                t.states[static_cast<std::size_t>(f)].c_str());
  cairo_move_to(cr, 4, L.cell_h + 11);
  cairo_show_text(cr, label);
  cairo_set_source_rgb(cr, 0.8, 0.8, 0.8);
  cairo_set_line_width(cr, 1);
  cairo_rectangle(cr, 0.5, 0.5, L.front_w + L.side_w - 1, L.cell_h + L.label_h - 1);
  cairo_stroke(cr);
}

}  // namespace

Status write_contact_sheet(const std::string& png, const dataset::Dataset& d, const std::vector<WorldTake>& takes,
                           const SheetOptions& o) {
  if (takes.empty()) return make_error(png + ": no takes to draw");
  Layout L;
  L.win = bounds(d, takes);
  L.cell_h = 130;
  L.scale = L.cell_h / (L.win.y1 - L.win.y0);
  L.front_w = std::ceil((L.win.x1 - L.win.x0) * L.scale);
  L.side_w = std::ceil((L.win.z1 - L.win.z0) * L.scale);
  const int rows = std::min<int>(o.max_rows, static_cast<int>(takes.size()));
  const double cell_w = L.front_w + L.side_w, cell_full_h = L.cell_h + L.label_h;
  const int width = static_cast<int>(cell_w * o.columns), height = static_cast<int>(cell_full_h * rows + 24);
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height);
  cairo_t* cr = cairo_create(surface);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_font_size(cr, 13);
  cairo_move_to(cr, 6, 16);
  const std::string title = d.name +
                            " — front view (left) and side view with the wall at left (right); "
                            "fingertip red, filled while touching the board; visitor grey";
  cairo_show_text(cr, title.c_str());
  for (int r = 0; r < rows; ++r) {
    const WorldTake& t = takes[static_cast<std::size_t>(r)];
    for (int c = 0; c < o.columns; ++c) {
      const int f = static_cast<int>((t.frames - 1) * (c + 0.5) / o.columns);
      cairo_save(cr);
      cairo_translate(cr, c * cell_w, 24 + r * cell_full_h);
      draw_cell(cr, d, t, f, L);
      cairo_restore(cr);
    }
  }
  cairo_destroy(cr);
  const cairo_status_t st = cairo_surface_write_to_png(surface, png.c_str());
  cairo_surface_destroy(surface);
  if (st != CAIRO_STATUS_SUCCESS) return make_error(png + ": " + cairo_status_to_string(st));
  return {};
}

}  // namespace kiosk::performer
