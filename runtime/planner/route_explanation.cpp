#include "planner/route_explanation.hpp"

#include <algorithm>
#include <string>

namespace kiosk::planner {
namespace {

Eigen::Vector3f on_wall(const map::WorldPoint& p) { return {p.x_m, p.y_m, 0.0f}; }

Eigen::Vector3f marker_of(const map::MapView& map, std::uint32_t dest) {
  const map::DestinationRecord& d = map.destinations()[dest];
  return on_wall(map.board_to_world(d.marker_u_m, d.marker_v_m));
}

void draw_polyline(RouteExplanation& out) {
  out.polyline.clear();
  out.leg_length_m.clear();
  for (const map::Leg& leg : out.legs) {
    out.polyline.push_back(on_wall(leg.start_m));
    out.leg_length_m.push_back((on_wall(leg.end_m) - on_wall(leg.start_m)).norm());
  }
  if (!out.legs.empty()) out.polyline.push_back(on_wall(out.legs.back().end_m));
}

}  // namespace

float RouteExplanation::length_m() const {
  float total = 0;
  for (float l : leg_length_m) total += l;
  return total;
}

Status explain_route(const map::MapView& map, std::uint32_t from, std::uint32_t to, RouteExplanation& out) {
  const std::size_t count = map.destinations().size();
  if (to >= count || (from != map::kNone && from >= count))
    return make_error(map.name() + ": no destination " + std::to_string(to >= count ? to : from) + " (the map has " +
                      std::to_string(count) + ")");
  out.from = from, out.to = to;
  const std::uint32_t from_node = from == map::kNone ? map.here_node() : map.destinations()[from].node;
  map::RouteFinder finder(map);
  if (Status s = finder.find(from_node, map.destinations()[to].node, out.path); !s) return s;
  map::LegBuilder builder;
  if (Status s = builder.build(map, out.path, from, to, out.legs); !s) return s;
  route_segments(out.legs, map.board(), out.segments);
  draw_polyline(out);
  out.here_world = on_wall(map.node_world(map.here_node()));
  out.from_marker_world = from == map::kNone ? out.here_world : marker_of(map, from);
  out.to_marker_world = marker_of(map, to);
  out.board_lower_edge_m = map.board().lower_edge_m;
  return {};
}

float fingertip_distance_m(const RouteExplanation& route, int leg, const Eigen::Vector3f& fingertip_world) {
  const Eigen::Vector3f uvn(fingertip_world.x(), fingertip_world.y() - route.board_lower_edge_m, fingertip_world.z());
  return route.segments.segments[static_cast<std::size_t>(leg)].distance(uvn);
}

void TraceProgress::update(const RouteExplanation& route, int leg, bool tracing,
                           const Eigen::Vector3f& fingertip_world) {
  if (leg >= 0 && leg != leg_) {
    legs_done_ = std::max(legs_done_, leg);
    leg_ = leg, progress_ = 0;
  }
  if (tracing && leg_ >= 0 && leg_ < static_cast<int>(route.legs.size()))
    progress_ = std::max(progress_, progress_along(route.legs[static_cast<std::size_t>(leg_)], fingertip_world));
}

float TraceProgress::traced_share(const RouteExplanation& route) const {
  const int n = static_cast<int>(route.legs.size());
  const int leg = std::min(leg_, n - 1);
  if (leg < 0) return 0;
  float done_m = 0, total_m = 0;
  for (int i = 0; i <= leg; ++i) {
    const float l = route.leg_length_m[static_cast<std::size_t>(i)];
    total_m += l;
    done_m += i < leg ? l : progress_ * l;
  }
  return total_m > 0 ? done_m / total_m : 1.0f;
}

std::span<const Eigen::Vector3f> TraceProgress::traced_polyline(const RouteExplanation& route) const {
  const int leg = std::min(leg_, static_cast<int>(route.legs.size()) - 1);
  if (leg < 0) return {};
  return std::span<const Eigen::Vector3f>(route.polyline).first(static_cast<std::size_t>(leg) + 2);
}

}  // namespace kiosk::planner
