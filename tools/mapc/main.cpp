// mapc: the map compiler. SOURCE (map.toml or an OpenStreetMap file) -> map.blob, and
// optionally the wall poster (PNG/PDF) and a JSON report. See README.md.
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <span>
#include <string>
#include <string_view>

#include "core/file_io.hpp"
#include "core/number_text.hpp"
#include "mapc/compile.hpp"
#include "mapc/load_source.hpp"
#include "mapc/poster.hpp"
#include "mapc/report_json.hpp"

namespace {

using namespace kiosk;
using namespace kiosk::mapsrc;

constexpr const char* kUsage =
    "usage: mapc SOURCE -o map.blob [--poster poster.png|poster.pdf] [--dpi N] [--report r.json]\n"
    "            [--drop-unreachable] [--max-off-network M] [--content-version N]\n"
    "  OpenStreetMap input only: [--board WxH] [--lower-edge M] [--rotation DEG] [--margin M]\n"
    "            [--steps-weight W] [--road-weight W] [--here LAT,LON]\n"
    "SOURCE: map.toml (schema: data/maps/README.md) or .osm / .osm.bz2 / .osm.gz / .pbf\n";

struct Args {
  std::string source, out, poster, report;
  double dpi = 150.0;
  CompileOptions compile;
  OsmOptions osm;
};

// Strict numbers (runtime/core/number_text.hpp): "1e3x", "abc" and "-1" where a count is
// meant are refused instead of read partly or wrapped.
bool parse_number(std::string_view flag, const char* text, double& out, std::string& why) {
  auto v = parse_real(flag, text, std::numeric_limits<double>::lowest());
  if (!v) return why = v.error().message, false;
  out = *v;
  return true;
}

bool parse_pair(std::string_view flag, const char* text, char sep, double& a, double& b, std::string& why) {
  const std::string t(text);
  const auto at = t.find(sep);
  if (at == std::string::npos) return why = std::string(flag) + ": '" + t + "' has no '" + sep + "'", false;
  return parse_number(flag, t.substr(0, at).c_str(), a, why) && parse_number(flag, t.substr(at + 1).c_str(), b, why);
}

bool parse_version(const char* text, std::uint64_t& out, std::string& why) {
  auto v = parse_unsigned("--content-version", text);
  if (!v) return why = v.error().message, false;
  out = *v;
  return true;
}

Result<Args> parse_args(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    auto value = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
    const char* v = nullptr;
    double x = 0, y = 0;
    bool ok = true;
    std::string why;
    if (arg == "-o" || arg == "--output") ok = (v = value()) && (a.out = v, true);
    else if (arg == "--poster") ok = (v = value()) && (a.poster = v, true);
    else if (arg == "--report") ok = (v = value()) && (a.report = v, true);
    else if (arg == "--dpi") ok = (v = value()) && parse_number(arg, v, a.dpi, why);
    else if (arg == "--drop-unreachable") a.compile.drop_unreachable = true;
    else if (arg == "--max-off-network")
      ok = (v = value()) && parse_number(arg, v, a.compile.max_off_network_m, why) && a.compile.max_off_network_m >= 0;
    else if (arg == "--content-version") ok = (v = value()) && parse_version(v, a.compile.content_version, why);
    else if (arg == "--board")
      ok = (v = value()) && parse_pair(arg, v, 'x', a.osm.board.width_m, a.osm.board.height_m, why);
    else if (arg == "--lower-edge") ok = (v = value()) && parse_number(arg, v, a.osm.board.lower_edge_m, why);
    else if (arg == "--rotation") ok = (v = value()) && parse_number(arg, v, a.osm.placement.rotation_deg, why);
    else if (arg == "--margin") ok = (v = value()) && parse_number(arg, v, a.osm.placement.margin_m, why);
    else if (arg == "--steps-weight")
      ok = (v = value()) && parse_number(arg, v, a.osm.steps_weight, why) && a.osm.steps_weight > 0;
    else if (arg == "--road-weight")
      ok = (v = value()) && parse_number(arg, v, a.osm.road_weight, why) && a.osm.road_weight > 0;
    else if (arg == "--here")
      ok = (v = value()) && parse_pair(arg, v, ',', x, y, why) && (a.osm.here = OsmOptions::LatLon{x, y}, true);
    else if (arg == "-h" || arg == "--help") return make_error("");
    else if (!arg.empty() && arg[0] == '-') return make_error("mapc: unknown option " + std::string(arg));
    else if (a.source.empty()) a.source = arg;
    else return make_error("mapc: more than one SOURCE");
    if (!ok) return make_error("mapc: " + (why.empty() ? std::string(arg) + ": missing value" : why));
  }
  if (a.source.empty() || a.out.empty()) return make_error("mapc: need SOURCE and -o map.blob");
  return a;
}

// Every output is checked before the work and all are replaced together after it: a bad
// --poster or --report path fails the run before anything, and no failure leaves a new blob
// beside an old poster.
int run(const Args& a) {
  for (const std::string* path : {&a.out, &a.report, &a.poster})
    if (auto s = path->empty() ? Status{} : check_output_path(*path); !s)
      return std::fprintf(stderr, "mapc: %s\n", s.error().message.c_str()), 1;
  auto source = load_source(a.source, a.osm);
  if (!source) return std::fprintf(stderr, "mapc: %s\n", source.error().message.c_str()), 1;
  auto compiled = compile_map(*source, a.compile);
  if (!compiled) return std::fprintf(stderr, "mapc: %s\n", compiled.error().message.c_str()), 1;
  StagedOutputs outputs;
  Status staged = outputs.stage(a.out, compiled->blob);
  if (staged && !a.report.empty()) staged = outputs.stage(a.report, report_json(compiled->report));
  if (staged && !a.poster.empty()) {
    auto poster = render_poster(*source, *compiled, {a.poster, a.dpi});
    staged = poster ? outputs.stage(a.poster, std::span<const std::byte>(*poster)) : Status{poster.error()};
  }
  if (staged) staged = outputs.commit();
  if (!staged) return std::fprintf(stderr, "mapc: %s\n", staged.error().message.c_str()), 1;
  const auto& r = compiled->report;
  std::printf(
      "mapc: %s: %zu nodes, %zu edges, %zu destinations (%zu unreachable dropped), "
      "1 board m = %.1f m -> %s (%zu bytes)\n",
      a.source.c_str(), r.nodes, r.edges, r.destinations.size() - r.unreachable.size(), r.unreachable.size(),
      r.ground_m_per_board_m, a.out.c_str(), compiled->blob.size());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  auto args = parse_args(argc, argv);
  if (!args) {
    if (!args.error().message.empty()) std::fprintf(stderr, "%s\n", args.error().message.c_str());
    std::fputs(kUsage, stderr);
    return 2;
  }
  return run(*args);
}
