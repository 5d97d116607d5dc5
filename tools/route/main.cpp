// route: finds a route on a map blob and prints its legs (text, or --json).
//   route --map MAP.blob [--from A] --to B [--json [FILE]]   FROM: "here" (default); A, B: id,
//                                                            name (en/ja), alias
// The older form `route MAP.blob FROM TO` still works.
#include <cstdio>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/cli.hpp"
#include "cli/output.hpp"
#include "map/destination_lookup.hpp"
#include "map/legs.hpp"
#include "map/map_view.hpp"
#include "planner/route_explanation.hpp"

namespace {

using namespace kiosk::map;

struct Args {
  std::string map, from = "here", to;
  std::optional<std::string> json;
  std::vector<std::string> old_form;  // MAP.blob FROM TO
};

nlohmann::ordered_json point(const WorldPoint& p) { return {p.x_m, p.y_m, p.z_m}; }

std::string name_of(const MapView& map, std::uint32_t dest) {
  if (dest == kNone) return {};
  return std::string(map.text(map.destinations()[dest].name_en));
}

std::string route_json(const MapView& map, const Route& route, const std::vector<Leg>& legs, std::uint32_t from,
                       std::uint32_t to) {
  nlohmann::ordered_json j;
  j["from"] = from == kNone ? "here" : std::string(map.text(map.destinations()[from].id));
  j["to"] = std::string(map.text(map.destinations()[to].id));
  j["length_m"] = route.length_m;
  j["ground_length_m"] = route.length_m * map.board().ground_m_per_board_m;
  j["legs"] = nlohmann::ordered_json::array();
  for (const Leg& l : legs) {
    nlohmann::ordered_json leg;
    leg["start_m"] = point(l.start_m);
    leg["end_m"] = point(l.end_m);
    leg["length_m"] = l.length_m;
    leg["turn"] = std::string(turn_name(l.turn));
    leg["turn_deg"] = l.turn_deg;
    leg["landmark"] =
        l.landmark == kNone ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(name_of(map, l.landmark));
    leg["text_en"] = l.text_en;
    leg["text_ja"] = l.text_ja;
    j["legs"].push_back(std::move(leg));
  }
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
}

void print_text(const MapView& map, const Route& route, const std::vector<Leg>& legs, std::uint32_t from,
                std::uint32_t to) {
  std::printf("%s -> %s: %.3f m on the board (about %.0f m), %zu legs\n",
              from == kNone ? "here" : name_of(map, from).c_str(), name_of(map, to).c_str(), double(route.length_m),
              double(route.length_m * map.board().ground_m_per_board_m), legs.size());
  for (std::size_t i = 0; i < legs.size(); ++i) {
    const Leg& l = legs[i];
    std::printf("  %zu. [%.3f, %.3f] -> [%.3f, %.3f]  %.3f m  %s%s%s\n     %s\n     %s\n", i + 1, double(l.start_m.x_m),
                double(l.start_m.y_m), double(l.end_m.x_m), double(l.end_m.y_m), double(l.length_m),
                std::string(turn_name(l.turn)).c_str(), l.landmark == kNone ? "" : " at ",
                name_of(map, l.landmark).c_str(), l.text_en.c_str(), l.text_ja.c_str());
  }
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  kiosk::cli::Parser cli("route", "finds a route on a map blob and prints its legs");
  cli.option("--map", a.map, "MAP.blob", "the map");
  cli.option("--from", a.from, "A", "where the route starts: \"here\" (default), a destination id, name or alias");
  cli.option("--to", a.to, "B", "the destination: id, English or Japanese name, or alias");
  cli.optional_value("--json", a.json, "FILE", "the route as JSON, to FILE or stdout, instead of the text");
  cli.positionals("MAP.blob FROM TO", a.old_form, "the older form of --map, --from and --to");
  if (auto exit = cli.parse(argc, argv)) return *exit;
  if (!a.old_form.empty()) {
    if (a.old_form.size() != 3 || cli.given("--map") || cli.given("--from") || cli.given("--to"))
      return cli.usage_error("give --map, --from and --to (or the older MAP.blob FROM TO)");
    a.map = a.old_form[0], a.from = a.old_form[1], a.to = a.old_form[2];
  }
  if (a.map.empty() || a.to.empty()) return cli.usage_error("--map and --to are required");
  if (a.json)
    if (auto s = kiosk::cli::check_output(*a.json); !s) return cli.fail(s.error().message);
  auto file = MapFile::open(a.map);
  if (!file) return cli.fail(file.error().message);
  const MapView& map = file->view();

  std::uint32_t from = kNone;
  if (a.from != "here") {
    auto f = find_destination(map, a.from);
    if (!f) return cli.fail(a.map + ": no destination '" + a.from + "'");
    from = *f;
  }
  auto to = find_destination(map, a.to);
  if (!to) return cli.fail(a.map + ": no destination '" + a.to + "'");

  kiosk::planner::RouteExplanation route;
  if (auto s = kiosk::planner::explain_route(map, from, *to, route); !s) return cli.fail(s.error().message);
  if (!a.json) return print_text(map, route.path, route.legs, from, *to), 0;
  if (auto s = kiosk::cli::write_output(*a.json, route_json(map, route.path, route.legs, from, *to)); !s)
    return cli.fail(s.error().message);
  return 0;
}
