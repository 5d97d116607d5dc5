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

// `off_network`: the places the extract clips away from every walkable way (mapc names them
// and, with --drop-unreachable, leaves them out).
void expect_connected_with_destinations(const std::string& path, std::size_t min_destinations,
                                        const std::vector<std::string>& off_network = {}) {
  auto src = mapsrc::read_osm(path);
  ASSERT_TRUE(src.ok()) << src.error().message;
  mapsrc::CompileOptions options;
  options.drop_unreachable = !off_network.empty();
  auto c = mapsrc::compile_map(*src, options);
  ASSERT_TRUE(c.ok()) << c.error().message;
  EXPECT_EQ(c->report.unreachable, off_network);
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
  // Two cafés stand on streets the extract's bounds cut off: 73 and 92 m from the kept ways.
  expect_connected_with_destinations(kWestOakland, 3, {"revolution-cafe", "bikes-4-life"});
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

// A main footway square and, about 90 m off it, a footway loop of its own around the Greenhouse:
// the import keeps the square (the largest network), the Greenhouse's nearest node is on it but
// far from the building, so mapc names it instead of guiding visitors to the wrong place.
constexpr const char* kDetachedLoopOsm = R"(<?xml version='1.0'?>
<osm version='0.6'>
<node id='1' lat='1.0000' lon='1.0000'/><node id='2' lat='1.0000' lon='1.0010'/>
<node id='3' lat='1.0010' lon='1.0010'/><node id='4' lat='1.0010' lon='1.0000'/>
<node id='5' lat='1.0005' lon='1.0005'/>
<way id='100'><nd ref='1'/><nd ref='2'/><nd ref='3'/><nd ref='4'/><nd ref='1'/><tag k='highway' v='footway'/></way>
<way id='101'><nd ref='1'/><nd ref='5'/><tag k='highway' v='footway'/></way>
<node id='11' lat='1.0016' lon='1.0000'/><node id='12' lat='1.0016' lon='1.0003'/>
<node id='13' lat='1.0019' lon='1.0003'/><node id='14' lat='1.0019' lon='1.0000'/>
<way id='102'><nd ref='11'/><nd ref='12'/><nd ref='13'/><nd ref='14'/><nd ref='11'/><tag k='highway' v='footway'/></way>
<node id='21' lat='1.00005' lon='1.0003'/><node id='22' lat='1.00005' lon='1.0005'/>
<node id='23' lat='1.00015' lon='1.0005'/><node id='24' lat='1.00015' lon='1.0003'/>
<way id='103'><nd ref='21'/><nd ref='22'/><nd ref='23'/><nd ref='24'/><nd ref='21'/><tag k='building' v='yes'/><tag k='name' v='Library'/></way>
<node id='31' lat='1.0017' lon='1.0001'/><node id='32' lat='1.0017' lon='1.0002'/>
<node id='33' lat='1.0018' lon='1.0002'/><node id='34' lat='1.0018' lon='1.0001'/>
<way id='104'><nd ref='31'/><nd ref='32'/><nd ref='33'/><nd ref='34'/><nd ref='31'/><tag k='building' v='yes'/><tag k='name' v='Greenhouse'/></way>
<node id='41' lat='1.0005' lon='1.0012' ><tag k='amenity' v='cafe'/><tag k='name' v='Kiosk Cafe'/></node>
</osm>
)";

std::string write_temp(const char* name, const char* text) {
  const auto path = (std::filesystem::temp_directory_path() / name).string();
  FILE* f = std::fopen(path.c_str(), "w");
  if (f) std::fputs(text, f), std::fclose(f);
  return path;
}

TEST(Osm, PlaceOffTheKeptNetworkIsNamedNotSnapped) {
  const auto path = write_temp("detached_loop_test.osm", kDetachedLoopOsm);
  auto src = mapsrc::read_osm(path);
  ASSERT_TRUE(src.ok()) << src.error().message;
  auto c = mapsrc::compile_map(*src);
  ASSERT_FALSE(c.ok());
  const auto& m = c.error().message;
  EXPECT_NE(m.find("farther than 30 m from any walkable way"), std::string::npos) << m;
  EXPECT_NE(m.find("greenhouse ("), std::string::npos) << m;
  EXPECT_EQ(m.find("library"), std::string::npos) << m;     // next to the square
  EXPECT_EQ(m.find("kiosk-cafe"), std::string::npos) << m;  // 22 m east of the square's side
  for (const auto& d : src->destinations) {
    if (d.id != "greenhouse") continue;
    EXPECT_GT(d.off_network_m, 70.0);  // to the square's corner, 78 m
    EXPECT_LT(d.off_network_m, 90.0);
  }

  mapsrc::CompileOptions drop;
  drop.drop_unreachable = true;
  auto dropped = mapsrc::compile_map(*src, drop);
  ASSERT_TRUE(dropped.ok()) << dropped.error().message;
  EXPECT_EQ(dropped->report.unreachable, std::vector<std::string>{"greenhouse"});
  mapsrc::CompileOptions lenient;
  lenient.max_off_network_m = 150.0;
  EXPECT_TRUE(mapsrc::compile_map(*src, lenient).ok());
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
