// route: finds a route on a map blob and prints its legs (text, or --json).
//   route MAP.blob FROM TO [--json]      FROM may be "here"; FROM/TO: id, name (en/ja), alias
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "map/destination_lookup.hpp"
#include "map/legs.hpp"
#include "map/map_view.hpp"
#include "planner/route_explanation.hpp"

namespace {

using namespace kiosk::map;

constexpr const char* kUsage = "usage: route MAP.blob FROM TO [--json]   (FROM may be \"here\")\n";

nlohmann::ordered_json point(const WorldPoint& p) { return {p.x_m, p.y_m, p.z_m}; }

std::string name_of(const MapView& map, std::uint32_t dest) {
  if (dest == kNone) return {};
  return std::string(map.text(map.destinations()[dest].name_en));
}

void print_json(const MapView& map, const Route& route, const std::vector<Leg>& legs, std::uint32_t from,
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
  std::printf("%s\n", j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace).c_str());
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
  std::vector<std::string> pos;
  bool json = false;
  for (int i = 1; i < argc; ++i) {
    if (std::string_view(argv[i]) == "--json") json = true;
    else pos.emplace_back(argv[i]);
  }
  if (pos.size() != 3) return std::fputs(kUsage, stderr), 2;
  auto file = MapFile::open(pos[0]);
  if (!file) return std::fprintf(stderr, "route: %s\n", file.error().message.c_str()), 1;
  const MapView& map = file->view();

  std::uint32_t from = kNone;
  if (pos[1] != "here") {
    auto f = find_destination(map, pos[1]);
    if (!f) return std::fprintf(stderr, "route: %s: no destination '%s'\n", pos[0].c_str(), pos[1].c_str()), 1;
    from = *f;
  }
  auto to = find_destination(map, pos[2]);
  if (!to) return std::fprintf(stderr, "route: %s: no destination '%s'\n", pos[0].c_str(), pos[2].c_str()), 1;

  kiosk::planner::RouteExplanation route;
  if (auto s = kiosk::planner::explain_route(map, from, *to, route); !s)
    return std::fprintf(stderr, "route: %s\n", s.error().message.c_str()), 1;
  json ? print_json(map, route.path, route.legs, from, *to) : print_text(map, route.path, route.legs, from, *to);
  return 0;
}
