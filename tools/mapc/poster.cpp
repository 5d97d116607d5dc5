#include "mapc/poster.hpp"

#include <cairo-pdf.h>
#include <cairo.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <span>

#include "core/file_io.hpp"
#include "map/registration_names.hpp"

namespace kiosk::mapsrc {
namespace {

constexpr double kInch_m = 0.0254;
constexpr const char* kFont = "Noto Sans CJK JP";

// Draws in board metres with v up; the cairo matrix turns that into device units.
class Painter {
 public:
  Painter(cairo_t* cr, const MapSource& s, const CompiledMap& c) : cr_(cr), s_(s), c_(c) {}

  void draw() {
    background();
    buildings();
    paths();
    destinations();
    here();
    north_arrow();
    title_and_attribution();
    registration_marks();
  }

 private:
  Vec2d board(Vec2d map_point) const { return c_.placement.apply(map_point); }
  void move(Vec2d b) { cairo_move_to(cr_, b.x, b.y); }
  void line(Vec2d b) { cairo_line_to(cr_, b.x, b.y); }
  void rgb(double r, double g, double b) { cairo_set_source_rgb(cr_, r, g, b); }

  void polygon(const std::vector<Vec2d>& outline) {
    cairo_new_path(cr_);
    for (std::size_t i = 0; i < outline.size(); ++i) {
      const Vec2d b = board(outline[i]);
      i == 0 ? move(b) : line(b);
    }
    cairo_close_path(cr_);
  }

  // Text centred at board point p, `size_m` tall; cairo's y axis is flipped back for glyphs.
  void text(Vec2d p, const std::string& t, double size_m, bool bold, double align = 0.5) {
    if (t.empty()) return;
    cairo_save(cr_);
    cairo_select_font_face(cr_, kFont, CAIRO_FONT_SLANT_NORMAL,
                           bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
    cairo_translate(cr_, p.x, p.y);
    cairo_scale(cr_, 1, -1);
    cairo_set_font_size(cr_, size_m);
    cairo_text_extents_t ext;
    cairo_text_extents(cr_, t.c_str(), &ext);
    cairo_move_to(cr_, -ext.width * align - ext.x_bearing, size_m * 0.35);
    cairo_show_text(cr_, t.c_str());
    cairo_restore(cr_);
  }

  void background() {
    rgb(0.98, 0.97, 0.93);
    cairo_paint(cr_);
    // The map area (board less margin), a slightly greener field.
    const double m = s_.placement.margin_m;
    cairo_rectangle(cr_, m, m, s_.board.width_m - 2 * m, s_.board.height_m - 2 * m);
    rgb(0.91, 0.94, 0.87);
    cairo_fill(cr_);
  }

  void buildings() {
    for (const auto& b : s_.buildings) {
      polygon(b.outline);
      rgb(0.80, 0.78, 0.74);
      cairo_fill_preserve(cr_);
      rgb(0.55, 0.53, 0.50);
      cairo_set_line_width(cr_, 0.0008);
      cairo_stroke(cr_);
    }
    for (std::size_t i = 0; i < s_.destinations.size(); ++i) {
      if (!kept(i) || s_.destinations[i].outline.empty()) continue;
      polygon(s_.destinations[i].outline);
      rgb(0.93, 0.80, 0.62);
      cairo_fill_preserve(cr_);
      rgb(0.55, 0.40, 0.25);
      cairo_set_line_width(cr_, 0.0012);
      cairo_stroke(cr_);
    }
  }

  void paths() {
    cairo_set_line_cap(cr_, CAIRO_LINE_CAP_ROUND);
    cairo_set_line_join(cr_, CAIRO_LINE_JOIN_ROUND);
    const map::PathKind order[] = {map::PathKind::road, map::PathKind::footway, map::PathKind::ramp,
                                   map::PathKind::steps};
    for (auto kind : order) {
      const bool road = kind == map::PathKind::road;
      for (int pass = 0; pass < 2; ++pass) {  // casing, then fill
        cairo_new_path(cr_);
        for (const auto& e : s_.edges) {
          if (e.kind != kind) continue;
          move(board(s_.nodes[e.a].at));
          line(board(s_.nodes[e.b].at));
        }
        const double w = road ? 0.007 : 0.004;
        cairo_set_line_width(cr_, pass == 0 ? w + 0.0016 : w);
        if (pass == 0) rgb(0.55, 0.55, 0.55);
        else if (road) rgb(0.99, 0.96, 0.80);
        else rgb(1, 1, 1);
        if (kind == map::PathKind::steps && pass == 1) {
          const double dash[] = {0.0015, 0.0015};
          cairo_set_dash(cr_, dash, 2, 0);
        }
        cairo_stroke(cr_);
        cairo_set_dash(cr_, nullptr, 0, 0);
      }
    }
  }

  bool kept(std::size_t i) const { return i < c_.report.destinations.size() && c_.report.destinations[i].reachable; }

  void destinations() {
    for (std::size_t i = 0; i < s_.destinations.size(); ++i) {
      if (!kept(i)) continue;
      const auto& d = s_.destinations[i];
      const Vec2d m = board(marker_of(s_, d));
      cairo_new_path(cr_);
      cairo_arc(cr_, m.x, m.y, 0.004, 0, 2 * std::numbers::pi);
      rgb(0.10, 0.35, 0.65);
      cairo_fill(cr_);
      rgb(0.10, 0.10, 0.10);
      text({m.x, m.y + 0.013}, d.name_en, 0.0085, true);
      rgb(0.25, 0.25, 0.25);
      text({m.x, m.y - 0.011}, d.name_ja, 0.0075, false);
    }
  }

  void here() {
    const Vec2d h = board(s_.nodes[s_.here].at);
    cairo_new_path(cr_);
    cairo_arc(cr_, h.x, h.y, 0.010, 0, 2 * std::numbers::pi);
    rgb(0.85, 0.10, 0.10);
    cairo_fill_preserve(cr_);
    rgb(1, 1, 1);
    cairo_set_line_width(cr_, 0.002);
    cairo_stroke(cr_);
    rgb(0.85, 0.10, 0.10);
    text({h.x + 0.016, h.y + 0.006}, "You are here", 0.011, true, 0.0);
    text({h.x + 0.016, h.y - 0.009}, "現在地", 0.010, true, 0.0);
  }

  void north_arrow() {
    const Vec2d c{s_.board.width_m - s_.placement.margin_m - 0.04, s_.board.height_m - s_.placement.margin_m - 0.05};
    const double a = s_.placement.rotation_deg * std::numbers::pi / 180.0;
    auto at = [&](double x, double y) {  // arrow shape rotated with the map
      return Vec2d{c.x + x * std::cos(a) - y * std::sin(a), c.y + x * std::sin(a) + y * std::cos(a)};
    };
    cairo_new_path(cr_);
    move(at(0, 0.025));
    line(at(0.010, -0.015));
    line(at(0, -0.007));
    line(at(-0.010, -0.015));
    cairo_close_path(cr_);
    rgb(0.15, 0.15, 0.15);
    cairo_fill(cr_);
    text(at(0, 0.036), "N", 0.011, true);
  }

  void title_and_attribution() {
    const double m = s_.placement.margin_m;
    rgb(0.10, 0.10, 0.10);
    std::string title = s_.title_en;
    if (!s_.title_ja.empty()) title += (title.empty() ? "" : "  ") + s_.title_ja;
    text({m + 0.005, s_.board.height_m - m * 0.55}, title, 0.016, true, 0.0);
    rgb(0.30, 0.30, 0.30);
    text({m + 0.005, m * 0.45}, s_.attribution, 0.0065, false, 0.0);
  }

  // Crosshairs with their names ("A lower-left"), which the appliance's calibration shows on the
  // wall while the crosshair is moved onto that mark (firmware/calibration/).
  void registration_marks() {
    rgb(0, 0, 0);
    cairo_set_line_width(cr_, 0.0005);
    const auto w = static_cast<float>(s_.board.width_m), h = static_cast<float>(s_.board.height_m);
    for (std::size_t i = 0; i < c_.marks.size(); ++i) {
      const map::RegistrationMark& r = c_.marks[i];
      // Above a lower mark, below an upper one: inside the print and clear of the title.
      const double dv = r.v_m < h / 2 ? 0.012 : -0.013;
      text({r.u_m, r.v_m + dv}, map::registration_mark_name(i, r, w, h), 0.0045, true);
    }
    for (const auto& r : c_.marks) {
      cairo_new_path(cr_);
      cairo_arc(cr_, r.u_m, r.v_m, 0.004, 0, 2 * std::numbers::pi);
      cairo_move_to(cr_, r.u_m - 0.008, r.v_m);
      cairo_line_to(cr_, r.u_m + 0.008, r.v_m);
      cairo_move_to(cr_, r.u_m, r.v_m - 0.008);
      cairo_line_to(cr_, r.u_m, r.v_m + 0.008);
      cairo_stroke(cr_);
    }
  }

  cairo_t* cr_;
  const MapSource& s_;
  const CompiledMap& c_;
};

bool ends_with(const std::string& s, const char* suffix) {
  const std::string t(suffix);
  return s.size() >= t.size() && s.compare(s.size() - t.size(), t.size(), t) == 0;
}

using SurfacePtr = std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)>;
using ContextPtr = std::unique_ptr<cairo_t, decltype(&cairo_destroy)>;

void paint(cairo_surface_t* surface, double units_per_m, const MapSource& s, const CompiledMap& c) {
  ContextPtr cr(cairo_create(surface), cairo_destroy);
  // Board metres, v up -> device units, y down.
  cairo_translate(cr.get(), 0, s.board.height_m * units_per_m);
  cairo_scale(cr.get(), units_per_m, -units_per_m);
  Painter(cr.get(), s, c).draw();
}

// cairo's stream writer: the whole file collects in memory, so it can be staged with the other
// outputs and nothing is written in place.
cairo_status_t append_bytes(void* closure, const unsigned char* data, unsigned int length) {
  auto* out = static_cast<std::vector<std::byte>*>(closure);
  const auto* first = reinterpret_cast<const std::byte*>(data);
  out->insert(out->end(), first, first + length);
  return CAIRO_STATUS_SUCCESS;
}

}  // namespace

PixelSize poster_pixels(const BoardGeometry& board, double dpi) {
  return {int(std::lround(board.width_m / kInch_m * dpi)), int(std::lround(board.height_m / kInch_m * dpi))};
}

Result<std::vector<std::byte>> render_poster(const MapSource& s, const CompiledMap& c, const PosterOptions& o) {
  const std::string where = o.path + ": poster: ";
  std::vector<std::byte> bytes;
  const bool pdf = ends_with(o.path, ".pdf");
  if (!pdf && !ends_with(o.path, ".png")) return make_error(where + "the file name must end in .png or .pdf");
  if (!pdf && !(o.dpi >= 10 && o.dpi <= 1200)) return make_error(where + "dpi must be within 10..1200");
  if (pdf) {
    const double pt_per_m = 72.0 / kInch_m;
    SurfacePtr surface(cairo_pdf_surface_create_for_stream(append_bytes, &bytes, s.board.width_m * pt_per_m,
                                                           s.board.height_m * pt_per_m),
                       cairo_surface_destroy);
    paint(surface.get(), pt_per_m, s, c);
    cairo_surface_finish(surface.get());
    if (auto st = cairo_surface_status(surface.get()); st != CAIRO_STATUS_SUCCESS)
      return make_error(where + cairo_status_to_string(st));
    return bytes;
  }
  const PixelSize px = poster_pixels(s.board, o.dpi);
  SurfacePtr surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, px.width, px.height), cairo_surface_destroy);
  if (auto st = cairo_surface_status(surface.get()); st != CAIRO_STATUS_SUCCESS)
    return make_error(where + cairo_status_to_string(st));
  paint(surface.get(), px.width / s.board.width_m, s, c);
  if (auto st = cairo_surface_write_to_png_stream(surface.get(), append_bytes, &bytes); st != CAIRO_STATUS_SUCCESS)
    return make_error(where + cairo_status_to_string(st));
  return bytes;
}

Status write_poster(const MapSource& s, const CompiledMap& c, const PosterOptions& o) {
  auto bytes = render_poster(s, c, o);
  if (!bytes) return bytes.error();
  return write_file_atomic(o.path, std::span<const std::byte>(*bytes));
}

}  // namespace kiosk::mapsrc
