// One route explanation, in the one form every user reads: the appliance (firmware/guide),
// the preview, evaluate and `route` all make it with explain_route() and measure it with the
// same two functions.
//
// From two ends (a destination, or "you are here") to: the nodes walked, the legs with their
// sentences (map/legs), the planner's board segments (leg ends off the board clamped onto it),
// the polyline the projector draws and each leg's length, and the markers' places. Then, per
// tick of the guide tracing it: how far the trace has got (TraceProgress: by the fingertip,
// never shrinking back when the finger lifts) and how far the fingertip is from the leg it
// traces (fingertip_distance_m: to the board segment the guide was asked to trace).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "core/result.hpp"
#include "map/legs.hpp"
#include "map/map_view.hpp"
#include "map/route_finder.hpp"
#include "planner/route_segments.hpp"

namespace kiosk::planner {

struct RouteExplanation {
  std::uint32_t from = map::kNone;        // a destination index, or kNone: "you are here"
  std::uint32_t to = map::kNone;          // a destination index
  map::Route path;                        // the nodes walked
  std::vector<map::Leg> legs;             // empty when both ends are the same place
  RouteSegments segments;                 // the legs on the board, as the planner traces them
  std::vector<Eigen::Vector3f> polyline;  // leg starts, then the last end (world, on the wall)
  std::vector<float> leg_length_m;
  Eigen::Vector3f here_world = Eigen::Vector3f::Zero();         // the "you are here" marker
  Eigen::Vector3f from_marker_world = Eigen::Vector3f::Zero();  // the start's marker (a destination's, or here)
  Eigen::Vector3f to_marker_world = Eigen::Vector3f::Zero();    // the destination's marker
  float board_lower_edge_m = 0;                                 // world y of the board's lower edge

  float length_m() const;
};

// Finds and builds the route from `from` (kNone: "you are here") to destination `to`.
// `out` is overwritten. Errors name the map and say why (no path, bad index).
Status explain_route(const map::MapView& map, std::uint32_t from, std::uint32_t to, RouteExplanation& out);

// The one fingertip metric: distance in metres from a fingertip (world) to leg `leg` as the
// planner traces it (its board segment, on the wall plane).
float fingertip_distance_m(const RouteExplanation& route, int leg, const Eigen::Vector3f& fingertip_world);

// How far the guide has traced the route, followed tick by tick.
class TraceProgress {
 public:
  void reset() { *this = TraceProgress(); }
  // Each tick: the leg the guide is on (-1 before the first), whether it is tracing it, and
  // where its fingertip is.
  void update(const RouteExplanation& route, int leg, bool tracing, const Eigen::Vector3f& fingertip_world);

  int leg() const { return leg_; }                  // -1: none yet
  int legs_done() const { return legs_done_; }      // legs traced before leg()
  float leg_progress() const { return progress_; }  // 0..1 along leg()
  // The route up to and including leg() and the share of it that is traced (for the overlay:
  // the legs before it whole, leg() as far as the finger has got). Empty before the first leg.
  float traced_share(const RouteExplanation& route) const;
  // The polyline of that part of the route: the legs' points up to the end of leg().
  std::span<const Eigen::Vector3f> traced_polyline(const RouteExplanation& route) const;

 private:
  int leg_ = -1;
  int legs_done_ = 0;
  float progress_ = 0;
};

}  // namespace kiosk::planner
