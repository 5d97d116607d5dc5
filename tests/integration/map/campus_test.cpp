// The default campus end to end: map.toml -> blob (in memory and through a file) -> routes and
// legs for every pair; the route program's JSON.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/file_io.hpp"
#include "map/destination_lookup.hpp"
#include "map/legs.hpp"
#include "map/route_finder.hpp"
#include "mapc/compile.hpp"
#include "mapc/toml_source.hpp"

namespace kiosk::map {
namespace {

const std::string kCampus = std::string(KIOSK_SOURCE_DIR) + "/data/maps/campus/map.toml";

mapsrc::CompiledMap compiled_campus() {
  auto src = mapsrc::read_map_toml(kCampus);
  EXPECT_TRUE(src.ok()) << src.error().message;
  auto c = mapsrc::compile_map(*src);
  EXPECT_TRUE(c.ok()) << c.error().message;
  return std::move(*c);
}

TEST(Campus, HasFifteenToThirtyDestinationsAllReachable) {
  auto c = compiled_campus();
  EXPECT_GE(c.report.destinations.size(), 15u);
  EXPECT_LE(c.report.destinations.size(), 30u);
  EXPECT_TRUE(c.report.unreachable.empty());
}

TEST(Campus, EveryDestinationHasLegsFromHere) {
  auto c = compiled_campus();
  auto view = MapView::open(c.blob, "campus.blob");
  ASSERT_TRUE(view.ok()) << view.error().message;
  RouteFinder finder(*view);
  LegBuilder legs_of;
  Route route;
  std::vector<Leg> legs;
  for (std::uint32_t d = 0; d < view->destinations().size(); ++d) {
    const auto& dest = view->destinations()[d];
    ASSERT_TRUE(finder.find(view->here_node(), dest.node, route).ok()) << view->text(dest.id);
    ASSERT_TRUE(legs_of.build(*view, route, kNone, d, legs).ok());
    EXPECT_GE(legs.size(), 1u) << view->text(dest.id);
    EXPECT_EQ(legs.back().turn, Turn::arrive);
    EXPECT_FALSE(legs.front().text_en.empty());
    EXPECT_FALSE(legs.front().text_ja.empty());
  }
}

TEST(Campus, BlobThroughAFileGivesTheSameRoutes) {
  auto c = compiled_campus();
  const auto path = (std::filesystem::temp_directory_path() / "campus_test_map.blob").string();
  ASSERT_TRUE(write_file_atomic(path, c.blob).ok());
  auto file = MapFile::open(path);
  ASSERT_TRUE(file.ok()) << file.error().message;
  auto memory = MapView::open(c.blob, "memory");
  ASSERT_TRUE(memory.ok());
  RouteFinder a(*memory), b(file->view());
  Route ra, rb;
  const auto n = memory->destinations().size();
  for (std::uint32_t i = 0; i < n; ++i)
    for (std::uint32_t j = 0; j < n; ++j) {
      const auto from = memory->destinations()[i].node, to = memory->destinations()[j].node;
      ASSERT_TRUE(a.find(from, to, ra).ok());
      ASSERT_TRUE(b.find(from, to, rb).ok());
      EXPECT_EQ(ra.nodes, rb.nodes);
    }
  std::filesystem::remove(path);
}

TEST(Campus, ShortestRouteIsNoLongerThanAnyTwoHopDetour) {
  // Triangle inequality through every other destination: A* returned a shortest path.
  auto c = compiled_campus();
  auto view = MapView::open(c.blob, "campus.blob");
  ASSERT_TRUE(view.ok());
  RouteFinder finder(*view);
  Route r;
  const auto dests = view->destinations();
  std::vector<float> cost(dests.size() * dests.size());
  for (std::size_t i = 0; i < dests.size(); ++i)
    for (std::size_t j = 0; j < dests.size(); ++j) {
      ASSERT_TRUE(finder.find(dests[i].node, dests[j].node, r).ok());
      cost[i * dests.size() + j] = r.cost;
    }
  for (std::size_t i = 0; i < dests.size(); ++i)
    for (std::size_t j = 0; j < dests.size(); ++j)
      for (std::size_t k = 0; k < dests.size(); ++k)
        EXPECT_LE(cost[i * dests.size() + j], cost[i * dests.size() + k] + cost[k * dests.size() + j] + 1e-4f);
}

std::string run(const std::string& command) {
  std::string out;
  FILE* p = popen(command.c_str(), "r");
  if (!p) return out;
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  pclose(p);
  return out;
}

TEST(Campus, RouteProgramPrintsLegsAsJson) {
  const std::string bin = KIOSK_BIN_DIR;
  const auto blob = (std::filesystem::temp_directory_path() / "campus_test_cli.blob").string();
  ASSERT_EQ(std::system((bin + "/mapc " + kCampus + " -o " + blob + " > /dev/null").c_str()), 0);
  const auto out = run(bin + "/route --map " + blob + " --from here --to 中央図書館 --json");
  EXPECT_EQ(run(bin + "/route " + blob + " here 中央図書館 --json"), out);  // the older form
  auto j = nlohmann::json::parse(out, nullptr, false);
  ASSERT_FALSE(j.is_discarded()) << out;
  ASSERT_TRUE(j.contains("legs"));
  ASSERT_TRUE(j.contains("length_m"));
  ASSERT_GE(j["legs"].size(), 1u);
  for (const auto& leg : j["legs"]) {
    for (const char* key : {"start_m", "end_m", "length_m", "turn", "landmark", "text_en", "text_ja"})
      EXPECT_TRUE(leg.contains(key)) << key;
    EXPECT_EQ(leg["start_m"][2].get<double>(), 0.0);
  }
  EXPECT_EQ(j["legs"].back()["turn"], "arrive");
  EXPECT_NE(std::system((bin + "/route --map " + blob + " --to nowhere > /dev/null 2>&1").c_str()), 0);
  std::filesystem::remove(blob);
}

}  // namespace
}  // namespace kiosk::map
