#include "map/legs.hpp"

#include <cmath>
#include <numbers>

#include "map/route_text.hpp"

namespace kiosk::map {
namespace {

struct Vec2 {
  float u, v;
};

Vec2 position(const MapView& map, std::uint32_t node) { return {map.nodes()[node].u_m, map.nodes()[node].v_m}; }
Vec2 sub(Vec2 a, Vec2 b) { return {a.u - b.u, a.v - b.v}; }

// Signed angle from a to b in degrees, counterclockwise (a left turn) positive.
float signed_angle_deg(Vec2 a, Vec2 b) {
  const float cross = a.u * b.v - a.v * b.u;
  const float dot = a.u * b.u + a.v * b.v;
  return std::atan2(cross, dot) * float(180.0 / std::numbers::pi);
}

Turn classify(float deg, float straight_below_deg) {
  const float a = std::fabs(deg);
  if (a < straight_below_deg) return Turn::straight;
  if (a > 165.0f) return Turn::u_turn;
  const bool left = deg > 0;
  if (a <= 45.0f) return left ? Turn::slight_left : Turn::slight_right;
  if (a <= 125.0f) return left ? Turn::left : Turn::right;
  return left ? Turn::sharp_left : Turn::sharp_right;
}

}  // namespace

std::string_view turn_name(Turn turn) {
  switch (turn) {
    case Turn::straight:
      return "straight";
    case Turn::slight_left:
      return "slight_left";
    case Turn::left:
      return "left";
    case Turn::sharp_left:
      return "sharp_left";
    case Turn::slight_right:
      return "slight_right";
    case Turn::right:
      return "right";
    case Turn::sharp_right:
      return "sharp_right";
    case Turn::u_turn:
      return "u_turn";
    case Turn::arrive:
      return "arrive";
  }
  return "?";
}

void LegBuilder::find_turns(const MapView& map, const Route& route) {
  const auto& nodes = route.nodes;
  cumulative_m_.assign(nodes.size(), 0.0f);
  for (std::size_t i = 1; i < nodes.size(); ++i) {
    const Vec2 d = sub(position(map, nodes[i]), position(map, nodes[i - 1]));
    cumulative_m_[i] = cumulative_m_[i - 1] + std::hypot(d.u, d.v);
  }
  breaks_.clear();
  breaks_.push_back(0);
  std::size_t leg_start = 0;
  for (std::size_t i = 1; i + 1 < nodes.size(); ++i) {
    const Vec2 so_far = sub(position(map, nodes[i]), position(map, nodes[leg_start]));
    const Vec2 next = sub(position(map, nodes[i + 1]), position(map, nodes[i]));
    if ((so_far.u == 0 && so_far.v == 0) || (next.u == 0 && next.v == 0)) continue;
    if (std::fabs(signed_angle_deg(so_far, next)) >= options_.turn_angle_deg) {
      breaks_.push_back(i);
      leg_start = i;
    }
  }
  breaks_.push_back(nodes.size() - 1);
}

// Repeatedly removes one end of the shortest leg while it is shorter than min_leg_m: the end
// shared with the shorter neighbour, so the short stroke joins the leg it disturbs least.
void LegBuilder::merge_short_legs() {
  while (breaks_.size() > 2) {
    const std::size_t legs = breaks_.size() - 1;
    auto leg_len = [&](std::size_t k) { return cumulative_m_[breaks_[k + 1]] - cumulative_m_[breaks_[k]]; };
    std::size_t shortest = 0;
    for (std::size_t k = 1; k < legs; ++k)
      if (leg_len(k) < leg_len(shortest)) shortest = k;
    if (leg_len(shortest) >= options_.min_leg_m) return;
    std::size_t remove;
    if (shortest == 0) remove = 1;
    else if (shortest == legs - 1) remove = shortest;
    else remove = leg_len(shortest - 1) < leg_len(shortest + 1) ? shortest : shortest + 1;
    breaks_.erase(breaks_.begin() + std::ptrdiff_t(remove));
  }
}

// The heading change at break k (an inner break), between the straight legs on either side.
float LegBuilder::turn_at(const MapView& map, const Route& route, std::size_t k) const {
  const Vec2 a = position(map, route.nodes[breaks_[k - 1]]);
  const Vec2 b = position(map, route.nodes[breaks_[k]]);
  const Vec2 c = position(map, route.nodes[breaks_[k + 1]]);
  return signed_angle_deg(sub(b, a), sub(c, b));
}

// After merging, two neighbouring legs may have become nearly collinear: join them.
void LegBuilder::drop_straight_breaks(const MapView& map, const Route& route) {
  for (std::size_t k = 1; k + 1 < breaks_.size();) {
    if (std::fabs(turn_at(map, route, k)) < options_.turn_angle_deg) breaks_.erase(breaks_.begin() + std::ptrdiff_t(k));
    else ++k;
  }
}

Status LegBuilder::build(const MapView& map, const Route& route, std::uint32_t from_dest, std::uint32_t to_dest,
                         std::vector<Leg>& out) {
  const auto node_count = map.nodes().size();
  for (std::uint32_t n : route.nodes)
    if (n >= node_count) return make_error(map.name() + ": route node out of range");
  if (to_dest != kNone && to_dest >= map.destinations().size())
    return make_error(map.name() + ": destination out of range");
  out.clear();
  if (route.nodes.size() < 2) return {};
  find_turns(map, route);
  merge_short_legs();
  drop_straight_breaks(map, route);

  const float scale = map.board().ground_m_per_board_m;
  const std::size_t legs = breaks_.size() - 1;
  out.resize(legs);
  for (std::size_t k = 0; k < legs; ++k) {
    Leg& leg = out[k];
    leg.start_node = route.nodes[breaks_[k]];
    leg.end_node = route.nodes[breaks_[k + 1]];
    leg.start_m = map.node_world(leg.start_node);
    leg.end_m = map.node_world(leg.end_node);
    leg.length_m = cumulative_m_[breaks_[k + 1]] - cumulative_m_[breaks_[k]];
    leg.ground_length_m = leg.length_m * scale;
    if (k + 1 == legs) {
      leg.turn = Turn::arrive;
      leg.turn_deg = 0.0f;
      leg.landmark = to_dest;
    } else {
      leg.turn_deg = turn_at(map, route, k + 1);
      leg.turn = classify(leg.turn_deg, options_.turn_angle_deg);
      const std::uint32_t l = map.nodes()[leg.end_node].landmark;
      leg.landmark = (l == from_dest || l == to_dest) ? kNone : l;
    }
    write_leg_text(map, leg, k == 0 && from_dest == kNone, leg.text_en, leg.text_ja);
  }
  return {};
}

}  // namespace kiosk::map
