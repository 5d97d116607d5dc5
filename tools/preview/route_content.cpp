#include "route_content.hpp"

#include "map/destination_lookup.hpp"
#include "map/route_finder.hpp"

namespace kiosk::preview {
namespace {

Result<std::uint32_t> find_end(const map::MapView& map, const std::string& query, bool here_allowed) {
  if (here_allowed && query == "here") return map::kNone;
  if (auto d = map::find_destination(map, query)) return *d;
  return make_error(map.name() + ": no destination '" + query + "' (an id, an English or Japanese name or an alias" +
                    (here_allowed ? std::string(", or \"here\")") : std::string(")")));
}

std::string name_of(const map::MapView& map, std::uint32_t dest) {
  if (dest == map::kNone) return "You are here";
  return std::string(map.text(map.destinations()[dest].name_en));
}

}  // namespace

std::string RouteContent::from_name() const { return name_of(map.view(), from_dest); }
std::string RouteContent::to_name() const { return name_of(map.view(), to_dest); }

Result<RouteContent> load_route(const std::string& motion_path, const std::string& map_path,
                                const std::string& from, const std::string& to) {
  auto db = motion::MotionDatabase::open_file(motion_path);
  if (!db) return db.error();
  auto file = map::MapFile::open(map_path);
  if (!file) return file.error();
  if (Status same = planner::check_same_board(file->view(), *db); !same) return same.error();
  RouteContent c{std::move(*db), std::move(*file), map::kNone, map::kNone, {}, {}};
  const map::MapView& map = c.map.view();
  auto from_dest = find_end(map, from, true);
  if (!from_dest) return from_dest.error();
  auto to_dest = find_end(map, to, false);
  if (!to_dest) return to_dest.error();
  c.from_dest = *from_dest, c.to_dest = *to_dest;

  const std::uint32_t from_node = c.from_dest == map::kNone ? map.here_node() : map.destinations()[c.from_dest].node;
  map::RouteFinder finder(map);
  map::Route route;
  if (Status s = finder.find(from_node, map.destinations()[c.to_dest].node, route); !s) return s.error();
  map::LegBuilder builder;
  if (Status s = builder.build(map, route, c.from_dest, c.to_dest, c.legs); !s) return s.error();
  if (c.legs.empty())
    return make_error(map.name() + ": " + from + " -> " + to + " is no route: both ends are the same place");
  planner::route_segments(c.legs, map.board(), c.segments);
  return c;
}

}  // namespace kiosk::preview
