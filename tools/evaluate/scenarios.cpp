#include "scenarios.hpp"

#include "core/random.hpp"

namespace kiosk::evaluate {
namespace {

float uniform(std::uint64_t& state, float lo, float hi) {
  return lo + (hi - lo) * static_cast<float>(splitmix64_next(state) >> 40) / static_cast<float>(1ull << 24);
}

}  // namespace

Result<std::vector<RouteCase>> make_routes(const map::MapView& map, int count, std::uint64_t seed) {
  auto destinations = map.destinations();
  if (destinations.size() < 2) return make_error(map.name() + ": fewer than two destinations to route between");
  std::vector<RouteCase> cases;
  std::uint64_t state = seed * 7919 + 1;
  for (int attempt = 0; static_cast<int>(cases.size()) < count && attempt < count * 20; ++attempt) {
    bool from_here = cases.empty() || splitmix64_next(state) % 4 == 0;
    std::uint32_t from = static_cast<std::uint32_t>(splitmix64_next(state) % destinations.size());
    std::uint32_t to = static_cast<std::uint32_t>(splitmix64_next(state) % destinations.size());
    if (!from_here && from == to) continue;
    RouteCase c;
    c.from = from_here ? "here" : std::string(map.text(destinations[from].id));
    c.to = std::string(map.text(destinations[to].id));
    if (!planner::explain_route(map, from_here ? map::kNone : from, to, c.route) || c.route.legs.empty()) continue;
    cases.push_back(std::move(c));
  }
  if (cases.empty()) return make_error(map.name() + ": no route with legs between its destinations");
  return cases;
}

std::vector<Eigen::Vector3f> make_visitors(const map::MapView& map, int count, std::uint64_t seed) {
  std::uint64_t state = seed * 104729 + 3;
  float w = map.board().width_m;
  std::vector<Eigen::Vector3f> visitors;
  for (int k = 0; k < count; ++k) {
    // Cycle left, centre, right so every few cases cover all three.
    float centre = (k % 3 == 0) ? -0.2f * w : (k % 3 == 1) ? 0.5f * w : 1.2f * w;
    visitors.emplace_back(centre + uniform(state, -0.2f, 0.2f), 0.0f, uniform(state, 0.8f, 2.5f));
  }
  return visitors;
}

}  // namespace kiosk::evaluate
