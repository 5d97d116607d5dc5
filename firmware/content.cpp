#include "content.hpp"

#include "map/route_finder.hpp"

namespace kiosk::firmware {
namespace {

Eigen::Vector3f on_wall(const map::WorldPoint& p) { return {p.x_m, p.y_m, 0.0f}; }

Status plan_route(const map::MapView& map, std::uint32_t dest, PlannedRoute& out) {
  out.destination = dest;
  map::RouteFinder finder(map);
  map::Route route;
  if (Status s = finder.find(map.here_node(), map.destinations()[dest].node, route); !s) return s;
  map::LegBuilder builder;
  if (Status s = builder.build(map, route, map::kNone, dest, out.legs); !s) return s;
  planner::route_segments(out.legs, map.board(), out.segments);
  for (const map::Leg& leg : out.legs) {
    out.polyline.push_back(on_wall(leg.start_m));
    out.leg_length_m.push_back((on_wall(leg.end_m) - on_wall(leg.start_m)).norm());
  }
  if (!out.legs.empty()) out.polyline.push_back(on_wall(out.legs.back().end_m));
  return {};
}

}  // namespace

Result<Content> load_content(const std::filesystem::path& dir) {
  auto motion = motion::MotionDatabase::open_file((dir / "motion.blob").string());
  if (!motion) return motion.error();
  auto map_file = map::MapFile::open((dir / "map.blob").string());
  if (!map_file) return map_file.error();
  if (Status same = planner::check_same_board(map_file->view(), *motion); !same) return same.error();
  Content c{std::move(*motion), std::move(*map_file), {}, {}, {}, {}};
  const map::MapView& map = c.map.view();
  if (map.destinations().empty()) return make_error(map.name() + ": no destinations: nothing to choose from");
  c.routes.resize(map.destinations().size());
  for (std::uint32_t d = 0; d < c.routes.size(); ++d) {
    if (Status s = plan_route(map, d, c.routes[d]); !s) return s.error();
    c.names_en.emplace_back(map.text(map.destinations()[d].name_en));
    c.names_ja.emplace_back(map.text(map.destinations()[d].name_ja));
  }
  if (std::filesystem::exists(dir / "poster.png")) c.poster_png = dir / "poster.png";
  return c;
}

}  // namespace kiosk::firmware
