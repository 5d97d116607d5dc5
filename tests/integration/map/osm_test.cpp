// Real OpenStreetMap extracts import into a connected network with named destinations:
// West Oakland (Debian's python-osmnx-doc) and, when present, the Montgomery College campus.
#include <gtest/gtest.h>

#include <filesystem>

#include "map/legs.hpp"
#include "map/route_finder.hpp"
#include "mapc/compile.hpp"
#include "mapc/osm_source.hpp"

namespace kiosk::map {
namespace {

const char* kWestOakland = "/usr/share/doc/python-osmnx-doc/examples/tests/input_data/West-Oakland.osm.bz2";
const std::string kCampusOsm = std::string(KIOSK_REALDATA_DIR) + "/osm-montgomery-college-rockville/campus.osm";

void expect_connected_with_destinations(const std::string& path, std::size_t min_destinations) {
  auto src = mapsrc::read_osm(path);
  ASSERT_TRUE(src.ok()) << src.error().message;
  auto c = mapsrc::compile_map(*src);
  ASSERT_TRUE(c.ok()) << c.error().message;
  EXPECT_TRUE(c->report.unreachable.empty());
  EXPECT_GE(c->report.destinations.size(), min_destinations);
  EXPECT_EQ(src->attribution, mapsrc::kOsmAttribution);
  auto view = MapView::open(c->blob, path);
  ASSERT_TRUE(view.ok()) << view.error().message;
  EXPECT_NE(view->text(view->board().attribution).find("OpenStreetMap"), std::string::npos);
  RouteFinder finder(*view);
  LegBuilder builder;
  Route r;
  std::vector<Leg> legs;
  for (std::uint32_t d = 0; d < view->destinations().size(); ++d) {
    ASSERT_TRUE(finder.find(view->here_node(), view->destinations()[d].node, r).ok());
    ASSERT_TRUE(builder.build(*view, r, kNone, d, legs).ok());
  }
  std::printf("%s: %zu nodes, %zu edges, %zu destinations\n", path.c_str(), c->report.nodes, c->report.edges,
              c->report.destinations.size());
}

TEST(Osm, WestOaklandImportsConnectedWithNamedDestinations) {
  if (!std::filesystem::exists(kWestOakland)) GTEST_SKIP() << "python-osmnx-doc not installed";
  expect_connected_with_destinations(kWestOakland, 3);
}

TEST(Osm, MontgomeryCollegeCampusImportsConnectedWithNamedDestinations) {
  if (!std::filesystem::exists(kCampusOsm)) GTEST_SKIP() << kCampusOsm << " absent";
  expect_connected_with_destinations(kCampusOsm, 10);
}

TEST(Osm, FileWithoutWalkableWaysIsRefused) {
  const auto path = (std::filesystem::temp_directory_path() / "no_ways_test.osm").string();
  FILE* f = std::fopen(path.c_str(), "w");
  ASSERT_TRUE(f);
  std::fputs(
      "<?xml version='1.0'?>\n<osm version='0.6'>\n"
      "<node id='1' lat='1' lon='1'/><node id='2' lat='1.001' lon='1'/>\n"
      "<way id='3'><nd ref='1'/><nd ref='2'/><tag k='highway' v='motorway'/></way>\n</osm>\n",
      f);
  std::fclose(f);
  auto src = mapsrc::read_osm(path);
  ASSERT_FALSE(src.ok());
  EXPECT_NE(src.error().message.find("no walkable ways"), std::string::npos) << src.error().message;
  std::filesystem::remove(path);
}

TEST(Osm, BrokenXmlIsAnErrorNotACrash) {
  const auto path = (std::filesystem::temp_directory_path() / "broken_test.osm").string();
  FILE* f = std::fopen(path.c_str(), "w");
  ASSERT_TRUE(f);
  std::fputs("<?xml version='1.0'?>\n<osm version='0.6'><node id='1' lat=", f);
  std::fclose(f);
  auto src = mapsrc::read_osm(path);
  ASSERT_FALSE(src.ok());
  EXPECT_EQ(src.error().message.rfind(path, 0), 0u) << src.error().message;
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace kiosk::map
