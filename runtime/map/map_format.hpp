// The sections of map.blob (kind "MAP "), written by tools/mapc and read in place by MapView.
// Plain-old-data records with fixed-size fields; every cross-reference is an index or a string
// offset that MapView::open() checks before anything else touches it (DESIGN.md §4).
//
// Coordinates: every position in the blob is in board metres (u to the right, v up, from the
// board's lower-left corner). The world frame of DESIGN.md §5 is x = u, y = lower_edge_m + v,
// z = 0 (the wall plane); see MapView::board_to_world().
#pragma once

#include <cstdint>

#include "blob/format.hpp"

namespace kiosk::map {

inline constexpr std::uint32_t kMapKind = blob::fourcc("MAP ");

inline constexpr std::uint32_t kTagBoard = blob::fourcc("BORD");         // 1 BoardRecord
inline constexpr std::uint32_t kTagNodes = blob::fourcc("NODE");         // NodeRecord[node_count]
inline constexpr std::uint32_t kTagEdgeOffsets = blob::fourcc("NOFS");   // uint32[node_count + 1]
inline constexpr std::uint32_t kTagEdges = blob::fourcc("EDGE");         // EdgeRecord (CSR)
inline constexpr std::uint32_t kTagDestinations = blob::fourcc("DEST");  // DestinationRecord[]
inline constexpr std::uint32_t kTagAliases = blob::fourcc("ALIS");       // uint32 string offsets
inline constexpr std::uint32_t kTagRegistration = blob::fourcc("REGM");  // RegistrationMark[]
inline constexpr std::uint32_t kTagStrings = blob::fourcc("STRS");       // string table

inline constexpr std::uint32_t kNone = 0xffffffffu;  // "no index" / "no string"

// The board the map was made for and where the map lies on it.
struct BoardRecord {
  float width_m;               // board width (u extent), metres
  float height_m;              // board height (v extent), metres
  float lower_edge_m;          // height of the board's lower edge above the floor (world y), metres
  float ground_m_per_board_m;  // map scale: metres on the ground per metre on the board
  // Map-to-board affine transform: u = m[0]*x + m[1]*y + m[2], v = m[3]*x + m[4]*y + m[5],
  // where (x east, y north) are source map metres.
  float map_to_board[6];
  float north_deg;          // direction of north on the board, degrees counterclockwise from +v
  std::uint32_t here_node;  // "you are here"
  std::uint32_t title_en;   // string offsets (kNone when absent)
  std::uint32_t title_ja;
  std::uint32_t attribution;  // e.g. "© OpenStreetMap contributors (ODbL)"
  std::uint32_t reserved;     // zero
};
static_assert(sizeof(BoardRecord) == 64);

struct NodeRecord {
  float u_m;  // board position, metres
  float v_m;
  std::uint32_t landmark;  // nearest destination within the landmark radius, or kNone
  std::uint32_t reserved;  // zero
};
static_assert(sizeof(NodeRecord) == 16);

// One directed edge; a walkable path is stored once in each direction.
struct EdgeRecord {
  std::uint32_t to;    // node index
  float length_m;      // straight distance between the two nodes on the board, metres
  float cost;          // search cost: length_m times the weight of the path kind (>= 0)
  std::uint32_t kind;  // PathKind
};
static_assert(sizeof(EdgeRecord) == 16);

enum class PathKind : std::uint32_t { footway = 0, steps = 1, road = 2, ramp = 3 };
inline constexpr std::uint32_t kPathKindCount = 4;

struct DestinationRecord {
  std::uint32_t id;       // string offset: stable id ("library")
  std::uint32_t name_en;  // string offsets: display names
  std::uint32_t name_ja;
  std::uint32_t category;     // string offset ("library", "cafe", ...) or kNone
  std::uint32_t first_alias;  // into ALIS
  std::uint32_t alias_count;
  std::uint32_t node;  // the walkable node the route ends at
  float marker_u_m;    // where the destination is drawn (building centre), board metres
  float marker_v_m;
  std::uint32_t reserved[3];
};
static_assert(sizeof(DestinationRecord) == 48);

// A crosshair printed on the poster at a known board position, for projector calibration.
struct RegistrationMark {
  float u_m;
  float v_m;
};
static_assert(sizeof(RegistrationMark) == 8);

}  // namespace kiosk::map
