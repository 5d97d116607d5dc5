// MapView: a validated, zero-copy view of map.blob. open() checks the container (BlobView) and
// then every index and string offset in the map sections, so that the route finder and the
// leg builder can index without checks afterwards. MapFile owns the mapping and the view.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "blob/reader.hpp"
#include "core/file_io.hpp"
#include "core/resident_window.hpp"
#include "core/result.hpp"
#include "map/map_format.hpp"

namespace kiosk::map {

struct WorldPoint {
  float x_m;  // world frame of DESIGN.md §5: x along the wall, y up, z out of the wall
  float y_m;
  float z_m;
};

class MapView {
 public:
  MapView() = default;

  // `name` (usually the file path) prefixes every error: "map.blob: section EDGE: ...". With a
  // `window` (the installer's bounded residency), the checks report what they read to it.
  static Result<MapView> open(std::span<const std::byte> bytes, const std::string& name,
                              ResidentWindow* window = nullptr);

  const BoardRecord& board() const { return *board_; }
  std::span<const NodeRecord> nodes() const { return nodes_; }
  std::span<const EdgeRecord> edges() const { return edges_; }
  std::span<const DestinationRecord> destinations() const { return destinations_; }
  std::span<const RegistrationMark> registration_marks() const { return marks_; }
  std::uint32_t here_node() const { return board_->here_node; }
  const std::string& name() const { return view_.name(); }
  const blob::BlobHeader& header() const { return view_.header(); }

  // Outgoing edges of a node (CSR).
  std::span<const EdgeRecord> edges_of(std::uint32_t node) const {
    return edges_.subspan(edge_offsets_[node], edge_offsets_[node + 1] - edge_offsets_[node]);
  }
  // A string offset that open() validated (or kNone, which gives "").
  std::string_view text(std::uint32_t offset) const;
  std::string_view alias(const DestinationRecord& d, std::uint32_t i) const {
    return text(aliases_[d.first_alias + i]);
  }

  // Smallest cost / length ratio over all edges: scales the straight-line A* heuristic so that
  // it stays admissible when some path kinds weigh less than 1.
  float min_cost_per_m() const { return min_cost_per_m_; }

  WorldPoint board_to_world(float u_m, float v_m) const { return {u_m, board_->lower_edge_m + v_m, 0.0f}; }
  WorldPoint node_world(std::uint32_t node) const { return board_to_world(nodes_[node].u_m, nodes_[node].v_m); }

 private:
  Status validate_board() const;
  Status validate_graph(ResidentWindow* window);
  Status validate_destinations() const;
  bool string_ok(std::uint32_t offset) const;

  blob::BlobView view_;
  const BoardRecord* board_ = nullptr;
  std::span<const NodeRecord> nodes_;
  std::span<const std::uint32_t> edge_offsets_;
  std::span<const EdgeRecord> edges_;
  std::span<const DestinationRecord> destinations_;
  std::span<const std::uint32_t> aliases_;
  std::span<const RegistrationMark> marks_;
  std::span<const char> strings_;
  float min_cost_per_m_ = 1.0f;
};

// A map blob mapped from a file, with its view. Move-only; the view points into the mapping,
// which stays put when the MapFile moves (it is held by pointer).
class MapFile {
 public:
  static Result<MapFile> open(const std::string& path);
  const MapView& view() const { return view_; }

 private:
  std::unique_ptr<MappedFile> file_;
  MapView view_;
};

}  // namespace kiosk::map
