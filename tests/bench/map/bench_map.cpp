// Map benchmarks (never asserting timings): route + legs over every destination pair of the
// default campus (budget 100 µs per pair), and compiling the West Oakland OSM extract (1 s).
#include <benchmark/benchmark.h>

#include <filesystem>

#include "map/legs.hpp"
#include "map/route_finder.hpp"
#include "mapc/compile.hpp"
#include "mapc/osm_source.hpp"
#include "mapc/toml_source.hpp"

namespace {

using namespace kiosk;

const char* kWestOakland = "/usr/share/doc/python-osmnx-doc/examples/tests/input_data/West-Oakland.osm.bz2";

void BM_CampusRouteAndLegsPerPair(benchmark::State& state) {
  auto src = mapsrc::read_map_toml(std::string(KIOSK_SOURCE_DIR) + "/data/maps/campus/map.toml");
  if (!src) return state.SkipWithError(src.error().message.c_str());
  auto compiled = mapsrc::compile_map(*src);
  if (!compiled) return state.SkipWithError(compiled.error().message.c_str());
  auto view = map::MapView::open(compiled->blob, "campus");
  if (!view) return state.SkipWithError(view.error().message.c_str());
  map::RouteFinder finder(*view);
  map::LegBuilder builder;
  map::Route route;
  std::vector<map::Leg> legs;
  const auto dests = view->destinations();
  std::size_t pair = 0;
  for (auto _ : state) {
    const auto from = std::uint32_t(pair % dests.size());
    const auto to = std::uint32_t((pair / dests.size()) % dests.size());
    ++pair;
    (void)finder.find(dests[from].node, dests[to].node, route);
    (void)builder.build(*view, route, from, to, legs);
    benchmark::DoNotOptimize(legs.data());
  }
}
BENCHMARK(BM_CampusRouteAndLegsPerPair)->Unit(benchmark::kMicrosecond);

void BM_CompileWestOakland(benchmark::State& state) {
  if (!std::filesystem::exists(kWestOakland)) return state.SkipWithError("python-osmnx-doc absent");
  for (auto _ : state) {
    auto src = mapsrc::read_osm(kWestOakland);
    if (!src) return state.SkipWithError(src.error().message.c_str());
    mapsrc::CompileOptions options;
    options.drop_unreachable = true;  // two cafés the extract cuts off its streets
    auto compiled = mapsrc::compile_map(*src, options);
    if (!compiled) return state.SkipWithError(compiled.error().message.c_str());
    benchmark::DoNotOptimize(compiled->blob.data());
  }
}
BENCHMARK(BM_CompileWestOakland)->Unit(benchmark::kMillisecond);

void BM_CompileRealdataCampus(benchmark::State& state) {
  const std::string path = std::string(KIOSK_REALDATA_DIR) + "/osm-montgomery-college-rockville/campus.osm";
  if (!std::filesystem::exists(path)) return state.SkipWithError("realdata campus absent");
  for (auto _ : state) {
    auto src = mapsrc::read_osm(path);
    if (!src) return state.SkipWithError(src.error().message.c_str());
    auto compiled = mapsrc::compile_map(*src);
    if (!compiled) return state.SkipWithError(compiled.error().message.c_str());
    benchmark::DoNotOptimize(compiled->blob.data());
  }
}
BENCHMARK(BM_CompileRealdataCampus)->Unit(benchmark::kMillisecond);

}  // namespace
