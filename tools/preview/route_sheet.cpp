#include "route_sheet.hpp"

#include <algorithm>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "frame_output.hpp"
#include "gl_stage.hpp"
#include "panels.hpp"
#include "poster_image.hpp"
#include "route_content.hpp"
#include "route_frames.hpp"
#include "route_overlay.hpp"
#include "route_playback.hpp"

namespace kiosk::preview {
namespace {

int fail(const Error& e) { return std::fprintf(stderr, "preview: %s\n", e.message.c_str()), 1; }

std::vector<Eigen::Vector3f> sheet_visitors(const Options& a, const map::BoardRecord& b) {
  std::vector<Eigen::Vector2f> xz = a.sheet_visitors_xz;
  if (xz.empty()) xz = {{0.2f * b.width_m, 1.5f}, {0.8f * b.width_m, 1.5f}};
  std::vector<Eigen::Vector3f> out;
  for (const Eigen::Vector2f& v : xz) out.emplace_back(v.x(), 0.0f, v.y());
  return out;
}

// `count` ticks spread evenly over those where the first variant traces a leg (over the
// explanation when it traces none), each in the middle of its share.
std::vector<std::size_t> picked_ticks(const PlayedVariant& v, int count) {
  std::vector<std::size_t> pool;
  for (std::size_t t = 0; t < v.ticks.size(); ++t)
    if (v.ticks[t].phase == planner::Phase::kTrace) pool.push_back(t);
  if (pool.empty())
    for (std::size_t t = 0; t < v.ticks.size(); ++t)
      if (v.ticks[t].explaining) pool.push_back(t);
  if (pool.empty()) return {};
  std::vector<std::size_t> out;
  for (int k = 0; k < count; ++k)
    out.push_back(pool[std::min(pool.size() - 1, static_cast<std::size_t>((k + 0.5) * pool.size() / count))]);
  return out;
}

struct SheetRun {
  const Options* a;
  std::optional<GlStage> stage;
  std::optional<render::Image> poster;
  std::optional<ContactSheet> sheet;
  PixelRect crop;  // of each panel: the label, the board and where the guide stands
  render::Image cropped;
};

// From the label left of the board to 0.9 m right of it, the floor to 15 cm above the board.
PixelRect crop_of(GlStage& stage, const map::BoardRecord& b) {
  const render::Homography& h = stage.renderer().homography();
  const Eigen::Vector2d top_left = h.to_px({-0.80, b.lower_edge_m + b.height_m + 0.15});
  const Eigen::Vector2d bottom_right = h.to_px({b.width_m + 0.90, 0.0});
  return {static_cast<int>(top_left.x()), static_cast<int>(top_left.y()), static_cast<int>(bottom_right.x()) + 1,
          static_cast<int>(bottom_right.y()) + 1};
}

Status open_stage(SheetRun& run, const RouteContent& c, const Playback& played) {
  if (run.stage) return {};
  auto poster = poster_or_placeholder(poster_path(*run.a), std::max(256, run.a->width));
  if (!poster) return poster.error();
  run.poster = std::move(*poster);
  const render::BindPose bind{played.bind_positions_m, played.bind_rotations};
  auto stage = GlStage::open(c.motion.skeleton(), stage_config(*run.a, c, run.a->width, run.a->height), &bind,
                             *run.poster, run.a->width, run.a->height);
  if (!stage) return stage.error();
  run.stage.emplace(std::move(*stage));
  run.crop = crop_of(*run.stage, c.map.view().board());
  const int panels = static_cast<int>(played.variants.size());
  run.sheet.emplace(run.a->sheet_frames, std::min(run.crop.x1 - run.crop.x0, 640) * panels);
  return {};
}

// One row: the route to `to` explained to a visitor at `visitor`.
Status add_row(SheetRun& run, const RouteContent& c, const Eigen::Vector3f& visitor) {
  auto played = play_route(c, run.a->variants, visitor);
  if (!played) return played.error();
  if (Status s = open_stage(run, c, *played); !s) return s;
  RouteOverlay overlay(c);
  FrameComposer composer(*run.stage, overlay, visitor, played->variants.size());
  char label[96];
  std::snprintf(label, sizeof label, "%s, visitor x %.2f", c.to_name().c_str(), visitor.x());
  composer.set_label(label);
  const std::vector<std::size_t> ticks = picked_ticks(played->variants[0], run.a->sheet_frames);
  if (ticks.empty()) return make_error(c.to_name() + ": the guide explained nothing to draw");
  std::fprintf(stderr, "%s (%zu legs), visitor at x %.2f z %.2f: ticks", c.to_name().c_str(), c.route.legs.size(),
               visitor.x(), visitor.z());
  for (std::size_t t : ticks) {
    std::fprintf(stderr, " %.1fs", static_cast<double>(t) / played->fps);
    if (Status s = composer.compose(*played, {}, t); !s) return s;
    crop_panels(composer.frame(), static_cast<int>(played->variants.size()), run.stage->width(), run.crop, run.cropped);
    run.sheet->add(run.cropped);
  }
  std::fprintf(stderr, "\n");
  return {};
}

}  // namespace

int run_route_sheet(const Options& a) {
  if (Status s = prepare_output_folder(a.out); !s) return fail(s.error());
  SheetRun run{&a, std::nullopt, std::nullopt, std::nullopt, {}, {}};
  for (const std::string& to : a.sheet_to) {
    auto content = load_route(a.motion, a.map, a.from, to);
    if (!content) return fail(content.error());
    for (const Eigen::Vector3f& visitor : sheet_visitors(a, content->map.view().board()))
      if (Status s = add_row(run, *content, visitor); !s) return fail(s.error());
  }
  const std::string path = a.out + "/sheet.png";
  if (Status s = run.sheet->write(path); !s) return fail(s.error());
  std::fprintf(stderr, "wrote %s: %zu rows of %d frames (body over board: %s%s)\n", path.c_str(),
               a.sheet_to.size() * (a.sheet_visitors_xz.empty() ? 2 : a.sheet_visitors_xz.size()), a.sheet_frames,
               a.body_over_board.c_str(), a.route_over_body ? ", route over body" : "");
  return 0;
}

}  // namespace kiosk::preview
