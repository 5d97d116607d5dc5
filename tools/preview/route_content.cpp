#include "route_content.hpp"

#include "map/destination_lookup.hpp"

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

std::string RouteContent::from_name() const { return name_of(map.view(), route.from); }
std::string RouteContent::to_name() const { return name_of(map.view(), route.to); }

Result<RouteContent> load_route(const std::string& motion_path, const std::string& map_path, const std::string& from,
                                const std::string& to) {
  auto db = motion::MotionDatabase::open_file(motion_path);
  if (!db) return db.error();
  auto file = map::MapFile::open(map_path);
  if (!file) return file.error();
  if (Status same = planner::check_same_board(file->view(), *db); !same) return same.error();
  RouteContent c{std::move(*db), std::move(*file), {}};
  const map::MapView& map = c.map.view();
  auto from_dest = find_end(map, from, true);
  if (!from_dest) return from_dest.error();
  auto to_dest = find_end(map, to, false);
  if (!to_dest) return to_dest.error();
  if (Status s = planner::explain_route(map, *from_dest, *to_dest, c.route); !s) return s.error();
  if (c.route.legs.empty())
    return make_error(map.name() + ": " + from + " -> " + to + " is no route: both ends are the same place");
  return c;
}

}  // namespace kiosk::preview
