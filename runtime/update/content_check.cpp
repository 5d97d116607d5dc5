#include "update/content_check.hpp"

#include <cstring>
#include <vector>

#include "core/file_io.hpp"
#include "map/legs.hpp"
#include "map/map_view.hpp"
#include "map/route_finder.hpp"
#include "motion/motion_database.hpp"
#include "planner/route_segments.hpp"

namespace kiosk::update {
namespace {

// The installer is ~10 MB resident before it reads a blob (libcurl, libsodium, libstdc++); what
// the checks leave resident comes on top. The section hashes read 1 MiB at a time, and the
// feature checks read six arrays side by side, so a small window: 2 MiB left a 16 MB peak for
// some 16-64 MB bundles, 256 KiB leaves 14.0 MB for any (one madvise per 256 KiB read, ~0.1 ms
// per 64 MB).
constexpr std::size_t kCheckWindowBytes = std::size_t{256} << 10;

// Each search reads the map's graph afresh; with a window its pages go back after each route.
Status plan_every_route(const map::MapView& map, ResidentWindow* window, ContentFacts& facts) {
  map::RouteFinder finder(map);
  map::LegBuilder builder;
  map::Route route;
  std::vector<map::Leg> legs;
  for (std::uint32_t d = 0; d < map.destinations().size(); ++d) {
    if (Status s = finder.find(map.here_node(), map.destinations()[d].node, route); !s)
      return make_error(map.name() + ": destination " + std::to_string(d) + " cannot be planned: " + s.error().message);
    if (Status s = builder.build(map, route, map::kNone, d, legs); !s)
      return make_error(map.name() + ": destination " + std::to_string(d) + ": " + s.error().message);
    ++facts.routes_planned;
    if (window != nullptr) window->release();
  }
  return {};
}

}  // namespace

Status check_poster(std::span<const std::byte> png, const std::string& name) {
  static constexpr unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (png.size() < 8 || std::memcmp(png.data(), kSignature, 8) != 0) return make_error(name + ": not a PNG image");
  return {};
}

Result<ContentFacts> check_content(std::span<const std::byte> motion_bytes, const std::string& motion_name,
                                   std::span<const std::byte> map_bytes, const std::string& map_name,
                                   ContentWindows windows) {
  auto motion = motion::MotionDatabase::open(motion_bytes, motion_name, windows.motion);
  if (!motion) return motion.error();
  auto map = map::MapView::open(map_bytes, map_name, windows.map);
  if (!map) return map.error();
  if (Status s = planner::check_same_board(*map, *motion); !s) return s.error();
  if (map->destinations().empty()) return make_error(map_name + ": no destinations: nothing to choose from");
  ContentFacts facts;
  facts.motion_frames = motion->frame_count();
  facts.motion_states = motion->state_count();
  facts.destinations = static_cast<std::uint32_t>(map->destinations().size());
  if (Status s = plan_every_route(*map, windows.map, facts); !s) return s.error();
  return facts;
}

Result<ContentFacts> check_content_dir(const std::filesystem::path& dir) {
  auto motion = MappedFile::open((dir / "motion.blob").string());
  if (!motion) return motion.error();
  auto map = MappedFile::open((dir / "map.blob").string());
  if (!map) return map.error();
  ResidentWindow motion_window(motion->bytes(), kCheckWindowBytes), map_window(map->bytes(), kCheckWindowBytes);
  auto facts = check_content(motion->bytes(), motion->path(), map->bytes(), map->path(), {&motion_window, &map_window});
  if (!facts) return facts.error();
  if (std::filesystem::exists(dir / "poster.png")) {
    auto poster = MappedFile::open((dir / "poster.png").string());
    if (!poster) return poster.error();
    if (Status s = check_poster(poster->bytes(), poster->path()); !s) return s.error();
  }
  return facts;
}

}  // namespace kiosk::update
