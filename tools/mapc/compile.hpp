// Compiling a MapSource into map.blob: checks the network (zero-length edges, coordinates
// outside the extent, destinations unreachable from "you are here"), fits the map onto the
// board, precomputes each node's landmark and lays out the sections of map/map_format.hpp.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/result.hpp"
#include "map/map_format.hpp"
#include "mapc/map_source.hpp"

namespace kiosk::mapsrc {

struct CompileOptions {
  bool drop_unreachable = false;  // leave unreachable destinations out instead of failing
  // A destination farther than this from every walkable way of the network is unreachable
  // (OSM imports: snapped places; mapc --max-off-network).
  double max_off_network_m = 30.0;
  std::uint64_t content_version = 1;
};

struct DestinationReport {
  std::string id;
  std::string name_en;
  std::string name_ja;
  bool reachable = false;
};

struct CompileReport {
  std::size_t nodes = 0;
  std::size_t edges = 0;  // undirected paths (the blob stores each in both directions)
  std::vector<DestinationReport> destinations;
  std::vector<std::string> unreachable;  // ids
  double board_w_m = 0.0;
  double board_h_m = 0.0;
  double ground_m_per_board_m = 0.0;
};

// Map metres to board metres: u = m[0]x + m[1]y + m[2], v = m[3]x + m[4]y + m[5].
struct MapToBoard {
  double m[6] = {1, 0, 0, 0, 1, 0};
  double scale = 1.0;  // board metres per map metre
  Vec2d apply(Vec2d p) const { return {m[0] * p.x + m[1] * p.y + m[2], m[3] * p.x + m[4] * p.y + m[5]}; }
};

struct CompiledMap {
  std::vector<std::byte> blob;
  CompileReport report;
  MapToBoard placement;
  std::vector<map::RegistrationMark> marks;
};

Result<CompiledMap> compile_map(const MapSource& source, const CompileOptions& options = {});

// The placement alone (the extent fitted into the board less the margin); for the poster.
Result<MapToBoard> fit_to_board(const MapSource& source);

// Marker position of a destination in map metres: its marker, its outline's centre, its node.
Vec2d marker_of(const MapSource& source, const SourceDestination& d);

// The registration marks for a board: inset from the four corners plus one off-centre at the
// top edge, so the pattern also tells which way is up.
std::vector<map::RegistrationMark> registration_marks(const BoardGeometry& board);

}  // namespace kiosk::mapsrc
