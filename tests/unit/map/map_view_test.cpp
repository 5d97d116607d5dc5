// MapView::open refuses blobs whose sections are intact containers but whose indices are not:
// each error names the blob and the section.
#include "map/map_view.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <limits>

#include "blob/writer.hpp"
#include "map_fixture.hpp"

namespace kiosk::map::testing {
namespace {

// Every map section as editable vectors, written back with fresh hashes.
struct Sections {
  std::vector<BoardRecord> board;
  std::vector<NodeRecord> nodes;
  std::vector<std::uint32_t> offsets;
  std::vector<EdgeRecord> edges;
  std::vector<DestinationRecord> dests;
  std::vector<std::uint32_t> aliases;
  std::vector<char> strings;

  explicit Sections(const MapView& v)
      : board{v.board()},
        nodes(v.nodes().begin(), v.nodes().end()),
        edges(v.edges().begin(), v.edges().end()),
        dests(v.destinations().begin(), v.destinations().end()) {
    offsets.push_back(0);
    for (std::uint32_t n = 0; n < nodes.size(); ++n)
      offsets.push_back(offsets.back() + std::uint32_t(v.edges_of(n).size()));
    for (const auto& d : dests)
      for (std::uint32_t a = 0; a < d.alias_count; ++a) {
        aliases.push_back(std::uint32_t(strings.size()));
        auto text = v.alias(d, a);
        strings.insert(strings.end(), text.begin(), text.end());
        strings.push_back('\0');
      }
    for (auto& d : dests) {  // ids/names re-pointed into the new table
      for (std::uint32_t* field : {&d.id, &d.name_en, &d.name_ja, &d.category}) {
        if (*field == kNone) continue;
        auto text = v.text(*field);
        *field = std::uint32_t(strings.size());
        strings.insert(strings.end(), text.begin(), text.end());
        strings.push_back('\0');
      }
    }
    board[0].title_en = board[0].title_ja = board[0].attribution = kNone;
  }

  std::vector<std::byte> write() const {
    blob::BlobWriter w(kMapKind);
    w.add_array(kTagBoard, board);
    w.add_array(kTagNodes, nodes);
    w.add_array(kTagEdgeOffsets, offsets);
    w.add_array(kTagEdges, edges);
    w.add_array(kTagDestinations, dests);
    w.add_array(kTagAliases, aliases);
    w.add_section(kTagStrings, std::as_bytes(std::span<const char>(strings)), strings.size());
    auto bytes = w.finish();
    EXPECT_TRUE(bytes.ok());
    return bytes.ok() ? *bytes : std::vector<std::byte>{};
  }
};

TestMap small_map() {
  auto s = make_source({{"a", {10, 10}}, {"b", {50, 10}}, {"c", {50, 50}}}, {{"a", "b"}, {"b", "c"}}, "a");
  add_destination(s, "hall", "c", "Hall", "講堂", {"auditorium"});
  return compile_or_fail(s);
}

std::string open_error(const std::function<void(Sections&)>& corrupt) {
  auto m = small_map();
  Sections s(m.view);
  corrupt(s);
  auto bytes = s.write();
  auto v = MapView::open(bytes, "bad.blob");
  return v.ok() ? std::string("(opened)") : v.error().message;
}

TEST(MapView, RebuiltSectionsOpen) {
  EXPECT_EQ(open_error([](Sections&) {}), "(opened)");
}

TEST(MapView, RefusesAnEdgeToAMissingNode) {
  auto e = open_error([](Sections& s) { s.edges[0].to = 7; });
  EXPECT_NE(e.find("bad.blob"), std::string::npos) << e;
  EXPECT_NE(e.find("EDGE"), std::string::npos) << e;
}

TEST(MapView, RefusesOffsetsThatDoNotCoverTheEdges) {
  auto e = open_error([](Sections& s) { s.offsets.back() += 1; });
  EXPECT_NE(e.find("NOFS"), std::string::npos) << e;
  e = open_error([](Sections& s) { s.offsets.pop_back(); });
  EXPECT_NE(e.find("NOFS"), std::string::npos) << e;
}

TEST(MapView, RefusesAHereNodeOutOfRange) {
  auto e = open_error([](Sections& s) { s.board[0].here_node = 3; });
  EXPECT_NE(e.find("BORD"), std::string::npos) << e;
}

TEST(MapView, RefusesAStringOffsetOutsideTheTable) {
  auto e = open_error([](Sections& s) { s.dests[0].name_en = 100000; });
  EXPECT_NE(e.find("DEST"), std::string::npos) << e;
  e = open_error([](Sections& s) { s.aliases[0] = std::uint32_t(s.strings.size()); });
  EXPECT_NE(e.find("ALIS"), std::string::npos) << e;
}

TEST(MapView, RefusesADestinationNodeOrAliasesOutOfRange) {
  auto e = open_error([](Sections& s) { s.dests[0].node = 3; });
  EXPECT_NE(e.find("DEST"), std::string::npos) << e;
  e = open_error([](Sections& s) { s.dests[0].alias_count = 0xffffffffu; });
  EXPECT_NE(e.find("DEST"), std::string::npos) << e;
}

TEST(MapView, RefusesANonFiniteNodeAndALandmarkOutOfRange) {
  auto e = open_error([](Sections& s) { s.nodes[1].u_m = std::numeric_limits<float>::quiet_NaN(); });
  EXPECT_NE(e.find("NODE"), std::string::npos) << e;
  e = open_error([](Sections& s) { s.nodes[1].landmark = 5; });
  EXPECT_NE(e.find("NODE"), std::string::npos) << e;
}

TEST(MapView, RefusesNegativeOrNaNLengthsAndCostsAndANonPositiveScale) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (auto corrupt : std::vector<std::function<void(Sections&)>>{
           [](Sections& s) { s.edges[0].length_m = -1.0f; }, [&](Sections& s) { s.edges[0].cost = nan; },
           [](Sections& s) { s.edges[0].cost = -std::numeric_limits<float>::infinity(); }}) {
    auto e = open_error(corrupt);
    EXPECT_NE(e.find("EDGE"), std::string::npos) << e;
  }
  auto e = open_error([](Sections& s) { s.board[0].ground_m_per_board_m = 0.0f; });
  EXPECT_NE(e.find("BORD"), std::string::npos) << e;
}

TEST(MapView, RefusesAnotherBlobKind) {
  auto m = small_map();
  blob::BlobWriter w(blob::fourcc("MOTN"));
  auto bytes = w.finish();
  ASSERT_TRUE(bytes.ok());
  EXPECT_FALSE(MapView::open(*bytes, "motion.blob").ok());
}

TEST(MapView, RefusesATruncatedFile) {
  auto m = small_map();
  auto bytes = m.blob;
  bytes.resize(bytes.size() / 2);
  auto v = MapView::open(bytes, "cut.blob");
  ASSERT_FALSE(v.ok());
  EXPECT_NE(v.error().message.find("cut.blob"), std::string::npos);
}

}  // namespace
}  // namespace kiosk::map::testing
