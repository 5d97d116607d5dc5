#include "map/map_view.hpp"

#include <cmath>
#include <utility>

#include "blob/strings.hpp"

namespace kiosk::map {
namespace {

bool finite(float f) { return std::isfinite(f); }

template <class T>
Status take_array(const blob::BlobView& view, std::uint32_t tag, std::span<const T>& out, bool required) {
  auto arr = required ? view.required_array<T>(tag) : view.array<T>(tag);
  if (!arr) return arr.error();
  out = *arr;
  return {};
}

}  // namespace

Result<MapView> MapView::open(std::span<const std::byte> bytes, const std::string& name, ResidentWindow* window) {
  auto blob = blob::BlobView::open(bytes, name, kMapKind, window);
  if (!blob) return blob.error();
  MapView map;
  map.view_ = std::move(*blob);
  const auto& v = map.view_;

  std::span<const BoardRecord> board;
  if (auto s = take_array(v, kTagBoard, board, true); !s) return s.error();
  if (board.size() != 1) return v.section_error(kTagBoard, "expected exactly one record");
  map.board_ = board.data();

  auto strings = v.section(kTagStrings);
  if (!strings) return v.section_error(kTagStrings, "missing");
  map.strings_ = {reinterpret_cast<const char*>(strings->data()), strings->size()};
  if (auto bad = blob::first_invalid_utf8(map.strings_))
    return v.section_error(kTagStrings, "byte " + std::to_string(*bad) + " is not UTF-8 (names must be UTF-8)");

  Status s;
  if (s = take_array(v, kTagNodes, map.nodes_, true); !s) return s.error();
  if (s = take_array(v, kTagEdgeOffsets, map.edge_offsets_, true); !s) return s.error();
  if (s = take_array(v, kTagEdges, map.edges_, true); !s) return s.error();
  if (s = take_array(v, kTagDestinations, map.destinations_, true); !s) return s.error();
  if (s = take_array(v, kTagAliases, map.aliases_, false); !s) return s.error();
  if (s = take_array(v, kTagRegistration, map.marks_, false); !s) return s.error();

  if (s = map.validate_board(); !s) return s.error();
  if (s = map.validate_graph(window); !s) return s.error();
  if (s = map.validate_destinations(); !s) return s.error();
  return map;
}

bool MapView::string_ok(std::uint32_t offset) const {
  return offset == kNone || blob::string_at(strings_, offset).has_value();
}

std::string_view MapView::text(std::uint32_t offset) const {
  if (offset == kNone) return {};
  return blob::string_at(strings_, offset).value_or(std::string_view{});
}

Status MapView::validate_board() const {
  const BoardRecord& b = *board_;
  if (!(finite(b.width_m) && b.width_m > 0 && finite(b.height_m) && b.height_m > 0))
    return view_.section_error(kTagBoard, "board size must be positive");
  if (!finite(b.lower_edge_m) || !finite(b.ground_m_per_board_m) || !finite(b.north_deg))
    return view_.section_error(kTagBoard, "non-finite value");
  if (!(b.ground_m_per_board_m > 0)) return view_.section_error(kTagBoard, "map scale is not positive");
  for (float m : b.map_to_board)
    if (!finite(m)) return view_.section_error(kTagBoard, "non-finite map transform");
  if (nodes_.empty()) return view_.section_error(kTagNodes, "no nodes");
  if (b.here_node >= nodes_.size())
    return view_.section_error(kTagBoard, "\"you are here\" node " + std::to_string(b.here_node) + " out of range (" +
                                              std::to_string(nodes_.size()) + " nodes)");
  for (std::uint32_t str : {b.title_en, b.title_ja, b.attribution})
    if (!string_ok(str)) return view_.section_error(kTagBoard, "string offset outside STRS");
  for (const auto& m : marks_)
    if (!finite(m.u_m) || !finite(m.v_m)) return view_.section_error(kTagRegistration, "non-finite mark");
  return {};
}

Status MapView::validate_graph(ResidentWindow* window) {
  const auto node_count = nodes_.size();
  for (std::size_t i = 0; i < node_count; ++i) {
    const auto& n = nodes_[i];
    if (!finite(n.u_m) || !finite(n.v_m))
      return view_.section_error(kTagNodes, "node " + std::to_string(i) + ": non-finite position");
    if (n.landmark != kNone && n.landmark >= destinations_.size())
      return view_.section_error(
          kTagNodes, "node " + std::to_string(i) + ": landmark " + std::to_string(n.landmark) + " out of range");
    advance(window, sizeof(NodeRecord));
  }
  if (edge_offsets_.size() != node_count + 1)
    return view_.section_error(kTagEdgeOffsets, "expected node count + 1 offsets");
  if (edge_offsets_.front() != 0 || edge_offsets_.back() != edges_.size())
    return view_.section_error(kTagEdgeOffsets, "offsets must run from 0 to the edge count");
  for (std::size_t i = 0; i < node_count; ++i)
    if (edge_offsets_[i] > edge_offsets_[i + 1])
      return view_.section_error(kTagEdgeOffsets, "offsets decrease at node " + std::to_string(i));
  advance(window, edge_offsets_.size_bytes());
  float min_ratio = 1.0f;
  bool any = false;
  for (std::size_t i = 0; i < edges_.size(); ++i) {
    const auto& e = edges_[i];
    if (e.to >= node_count)
      return view_.section_error(kTagEdges, "edge " + std::to_string(i) + " points to node " + std::to_string(e.to) +
                                                " of " + std::to_string(node_count));
    if (!finite(e.length_m) || e.length_m < 0 || !finite(e.cost) || e.cost < 0)
      return view_.section_error(kTagEdges, "edge " + std::to_string(i) + ": bad length or cost");
    if (e.kind >= kPathKindCount) return view_.section_error(kTagEdges, "edge " + std::to_string(i) + ": unknown kind");
    if (e.length_m > 0) {
      float ratio = e.cost / e.length_m;
      if (!any || ratio < min_ratio) min_ratio = ratio;
      any = true;
    }
    advance(window, sizeof(EdgeRecord));
  }
  min_cost_per_m_ = any ? min_ratio : 1.0f;
  return {};
}

Status MapView::validate_destinations() const {
  for (std::size_t i = 0; i < destinations_.size(); ++i) {
    const auto& d = destinations_[i];
    const std::string which = "destination " + std::to_string(i);
    if (d.node >= nodes_.size()) return view_.section_error(kTagDestinations, which + ": node out of range");
    if (d.id == kNone || !string_ok(d.id) || !string_ok(d.name_en) || !string_ok(d.name_ja) || !string_ok(d.category))
      return view_.section_error(kTagDestinations, which + ": string offset outside STRS");
    if (!finite(d.marker_u_m) || !finite(d.marker_v_m))
      return view_.section_error(kTagDestinations, which + ": non-finite marker");
    if (d.first_alias > aliases_.size() || d.alias_count > aliases_.size() - d.first_alias)
      return view_.section_error(kTagDestinations, which + ": aliases out of range");
  }
  for (std::size_t i = 0; i < aliases_.size(); ++i)
    if (aliases_[i] == kNone || !string_ok(aliases_[i]))
      return view_.section_error(kTagAliases, "alias " + std::to_string(i) + ": string offset outside STRS");
  return {};
}

Result<MapFile> MapFile::open(const std::string& path) {
  auto mapped = MappedFile::open(path);
  if (!mapped) return mapped.error();
  MapFile file;
  file.file_ = std::make_unique<MappedFile>(std::move(*mapped));
  auto view = MapView::open(file.file_->bytes(), path);
  if (!view) return view.error();
  file.view_ = std::move(*view);
  return file;
}

}  // namespace kiosk::map
