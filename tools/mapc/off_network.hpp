// How far a destination lies from the walkable network it is routed on. The OSM importer snaps
// each place to the nearest node of the largest connected network; a place beside a footway that
// is not connected to it (a building on its own loop) would be snapped tens of metres away and the
// guide would say "it is in front of you" where it is not. mapc refuses such places by name.
#pragma once

#include <vector>

#include "mapc/map_source.hpp"

namespace kiosk::mapsrc {

// How far the OSM importer measures a place's distance exactly; beyond it the distance is
// "more than" this (mapc's refusal says so).
inline constexpr double kOffNetworkSearchM = 500.0;

// The network's segments in a uniform grid, for distance queries near each destination.
class NetworkIndex {
 public:
  NetworkIndex(const MapSource& source, double cell_m);

  // Distance from the place (its outline, else its marker, else its node) to the nearest walkable
  // segment: exact up to `search_m`, and some value > search_m beyond it.
  double distance_m(const MapSource& source, const SourceDestination& d, double search_m) const;

 private:
  double point_distance(Vec2d p, double search_m) const;
  double segment_distance(Vec2d a, Vec2d b, double search_m) const;
  template <class F>
  void for_cells_near(Vec2d lo, Vec2d hi, double search_m, F&& visit) const;

  const MapSource& source_;
  double cell_m_;
  Vec2d origin_;
  int columns_ = 1, rows_ = 1;
  std::vector<std::vector<std::uint32_t>> cells_;  // edge indices per cell
};

}  // namespace kiosk::mapsrc
