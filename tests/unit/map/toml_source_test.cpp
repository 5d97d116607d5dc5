// map.toml parsing and compile checks: each bad input is a clear error naming the file.
#include "mapc/toml_source.hpp"

#include <gtest/gtest.h>

#include "map/map_view.hpp"
#include "mapc/compile.hpp"

namespace kiosk::mapsrc {
namespace {

const std::string kGood = R"(
[map]
title_en = "Test"
here = "a"
extent_min = [0, 0]
extent_max = [100, 100]
[nodes]
a = [10, 10]
b = [50, 10]
c = [50, 50]
[[path]]
nodes = ["a", "b", "c"]
[[destination]]
id = "hall"
name_en = "Hall"
name_ja = "講堂"
aliases = ["auditorium"]
node = "c"
outline = [[55, 45], [70, 45], [70, 60]]
)";

std::string error_of(const std::string& text, CompileOptions options = {}) {
  auto src = parse_map_toml(text, "bad.toml");
  if (!src) return src.error().message;
  auto compiled = compile_map(*src, options);
  return compiled ? std::string("(ok)") : compiled.error().message;
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? s : s.replace(at, from.size(), to);
}

TEST(MapToml, GoodSourceParsesAndCompiles) {
  auto src = parse_map_toml(kGood, "good.toml");
  ASSERT_TRUE(src.ok()) << src.error().message;
  EXPECT_EQ(src->nodes.size(), 3u);
  EXPECT_EQ(src->edges.size(), 2u);
  ASSERT_EQ(src->destinations.size(), 1u);
  EXPECT_EQ(src->destinations[0].aliases, std::vector<std::string>{"auditorium"});
  EXPECT_EQ(error_of(kGood), "(ok)");
}

// map.blob's build id is derived from what was compiled: never zero, the same for the same
// source and options, another for another source or content version.
TEST(MapToml, BuildIdIsDerivedFromTheInputs) {
  auto id_of = [](const std::string& text, std::uint64_t version) {
    auto src = parse_map_toml(text, "good.toml");
    EXPECT_TRUE(src.ok());
    CompileOptions options;
    options.content_version = version;
    auto compiled = compile_map(*src, options);
    EXPECT_TRUE(compiled.ok()) << compiled.error().message;
    auto view = map::MapView::open(compiled->blob, "good.blob");
    EXPECT_TRUE(view.ok()) << view.error().message;
    const auto& id = view->header().build_id;
    return std::vector<std::uint8_t>(std::begin(id), std::end(id));
  };
  const auto id = id_of(kGood, 1);
  EXPECT_NE(id, std::vector<std::uint8_t>(16, 0));
  EXPECT_EQ(id_of(kGood, 1), id);
  EXPECT_NE(id_of(kGood, 2), id);
  EXPECT_NE(id_of(replace(kGood, "c = [50, 50]", "c = [50, 60]"), 1), id);
}

TEST(MapToml, SyntaxErrorNamesFileAndLine) {
  auto e = error_of("[map\nhere = 1\n");
  EXPECT_EQ(e.rfind("bad.toml:1:", 0), 0u) << e;
}

TEST(MapToml, UnknownNodeInAPath) {
  auto e = error_of(replace(kGood, "[\"a\", \"b\", \"c\"]", "[\"a\", \"b\", \"x\"]"));
  EXPECT_NE(e.find("unknown node 'x'"), std::string::npos) << e;
  EXPECT_EQ(e.rfind("bad.toml:", 0), 0u) << e;
}

TEST(MapToml, DuplicateNodeAndDestinationIds) {
  auto e = error_of(replace(kGood, "c = [50, 50]", "c = [50, 50]\nb = [60, 60]"));
  EXPECT_EQ(e.rfind("bad.toml:", 0), 0u) << e;
  e = error_of(kGood + "[[destination]]\nid = \"hall\"\nname_en = \"Hall 2\"\nnode = \"b\"\n");
  EXPECT_NE(e.find("duplicate destination id 'hall'"), std::string::npos) << e;
}

TEST(MapToml, ZeroLengthEdge) {
  auto e = error_of(replace(kGood, "c = [50, 50]", "c = [50, 10]"));
  EXPECT_NE(e.find("zero length"), std::string::npos) << e;
}

TEST(MapToml, CoordinatesOutsideTheExtent) {
  auto e = error_of(replace(kGood, "c = [50, 50]", "c = [50, 150]"));
  EXPECT_NE(e.find("node 'c'"), std::string::npos) << e;
  EXPECT_NE(e.find("outside the map extent"), std::string::npos) << e;
}

TEST(MapToml, DisconnectedNetworkNamesTheUnreachableDestinations) {
  auto text = replace(kGood, "nodes = [\"a\", \"b\", \"c\"]", "nodes = [\"a\", \"b\"]");
  text = replace(text, "c = [50, 50]", "c = [50, 50]\nd = [90, 90]");
  text += "[[path]]\nnodes = [\"c\", \"d\"]\n";
  auto e = error_of(text);
  EXPECT_NE(e.find("not reachable"), std::string::npos) << e;
  EXPECT_NE(e.find("hall"), std::string::npos) << e;
  CompileOptions drop;
  drop.drop_unreachable = true;
  EXPECT_EQ(error_of(text, drop), "(ok)");
  auto src = parse_map_toml(text, "bad.toml");
  ASSERT_TRUE(src.ok());
  auto compiled = compile_map(*src, drop);
  ASSERT_TRUE(compiled.ok());
  EXPECT_EQ(compiled->report.unreachable, std::vector<std::string>{"hall"});
}

TEST(MapToml, MissingHereAndBadKinds) {
  EXPECT_NE(error_of(replace(kGood, "here = \"a\"", "")).find("here"), std::string::npos);
  auto e = error_of(replace(kGood, "nodes = [\"a\", \"b\", \"c\"]", "kind = \"lava\"\nnodes = [\"a\", \"b\", \"c\"]"));
  EXPECT_EQ(e.rfind("bad.toml:12: path.kind: unknown path kind 'lava'", 0), 0u) << e;  // file:line: key: what
  e = error_of(replace(kGood, "a = [10, 10]", "a = [10, \"x\"]"));
  EXPECT_NE(e.find("finite number"), std::string::npos) << e;
}

// A misspelt key would otherwise be dropped silently (a station's aliases lost, mapc exit 0).
TEST(MapToml, UnknownKeysAreRefusedNamingFileLineAndKey) {
  std::string e = error_of(replace(kGood, "aliases = [", "alises = ["));
  EXPECT_EQ(e.rfind("bad.toml:17: destination.alises: unknown key", 0), 0u) << e;
  e = error_of(replace(kGood, "[map]\n", "[map]\ntitel_en = \"x\"\n"));
  EXPECT_EQ(e.rfind("bad.toml:3: map.titel_en: unknown key", 0), 0u) << e;
  e = error_of("[mapp]\n" + kGood);
  EXPECT_EQ(e.rfind("bad.toml:1: mapp: unknown key", 0), 0u) << e;
}

TEST(MapToml, MissingFileIsAnError) {
  auto src = read_map_toml("/nonexistent/map.toml");
  ASSERT_FALSE(src.ok());
  EXPECT_NE(src.error().message.find("/nonexistent/map.toml"), std::string::npos);
}

}  // namespace
}  // namespace kiosk::mapsrc
