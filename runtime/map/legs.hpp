// Legs: a route cut into the straight strokes a person traces on a wall map. The path is
// split at real turns (the heading changes by more than turn_angle_deg from the direction the
// leg has had since it began, so gentle curves accumulate into a turn instead of vanishing),
// legs shorter than min_leg_m are merged into a neighbour, and each leg gets its turn at the
// end, the nearest named landmark there and a sentence in English and Japanese.
//
// Each leg is a segment on the board plane in the world frame of DESIGN.md §5 (z = 0): the
// input W = {w_0 ... w_m} of the paper. LegBuilder keeps its scratch buffers between calls.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/result.hpp"
#include "map/map_view.hpp"
#include "map/route_finder.hpp"

namespace kiosk::map {

enum class Turn : std::uint8_t {
  straight,
  slight_left,
  left,
  sharp_left,
  slight_right,
  right,
  sharp_right,
  u_turn,
  arrive,  // the last leg ends at the destination
};
std::string_view turn_name(Turn turn);  // "left", "slight_right", "arrive", ...

struct Leg {
  WorldPoint start_m;  // world frame, metres (z = 0: on the board)
  WorldPoint end_m;
  float length_m = 0.0f;         // along the path on the board, metres
  float ground_length_m = 0.0f;  // the same on the ground (length_m × map scale)
  Turn turn = Turn::arrive;      // what the visitor does at end_m
  float turn_deg = 0.0f;         // signed heading change at end_m, counterclockwise positive
  std::uint32_t start_node = kNone;
  std::uint32_t end_node = kNone;
  std::uint32_t landmark = kNone;  // destination index named at the turn (the goal when arriving)
  std::string text_en;
  std::string text_ja;
};

struct LegOptions {
  float turn_angle_deg = 30.0f;  // heading changes below this are "straight on"
  float min_leg_m = 0.03f;       // board metres; shorter legs are merged (3 cm ≈ a finger width)
};

class LegBuilder {
 public:
  explicit LegBuilder(LegOptions options = {}) : options_(options) {}

  // from_dest / to_dest: destination indices, or kNone (from "you are here" / to a bare node);
  // they keep a landmark from repeating the start or the goal and name the goal at the end.
  // A route of a single node gives no legs.
  Status build(const MapView& map, const Route& route, std::uint32_t from_dest, std::uint32_t to_dest,
               std::vector<Leg>& out);

 private:
  void find_turns(const MapView& map, const Route& route);
  void merge_short_legs();
  void drop_straight_breaks(const MapView& map, const Route& route);
  float turn_at(const MapView& map, const Route& route, std::size_t k) const;

  LegOptions options_;
  std::vector<float> cumulative_m_;  // path length from the start to node i of the route
  std::vector<std::size_t> breaks_;  // route positions where legs start/end
};

}  // namespace kiosk::map
