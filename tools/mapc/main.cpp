// mapc: the map compiler. SOURCE (map.toml or an OpenStreetMap file) -> map.blob, and
// optionally the wall poster (PNG/PDF) and a JSON report. See README.md.
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "cli/cli.hpp"
#include "cli/output.hpp"
#include "core/file_io.hpp"
#include "core/number_text.hpp"
#include "mapc/compile.hpp"
#include "mapc/load_source.hpp"
#include "mapc/poster.hpp"
#include "mapc/report_json.hpp"

namespace {

using namespace kiosk;
using namespace kiosk::mapsrc;

struct Args {
  std::string source, out, poster;
  std::optional<std::string> report;  // --json [FILE]: "" is stdout
  double dpi = 150.0;
  CompileOptions compile;
  OsmOptions osm;
};

// "WxH" or "LAT,LON": two strict numbers around `sep` (runtime/core/number_text.hpp).
Status parse_pair(const std::string& flag, const std::string& t, char sep, double& a, double& b) {
  const auto at = t.find(sep);
  if (at == std::string::npos) return make_error(flag + ": '" + t + "' has no '" + sep + "'");
  const double lowest = std::numeric_limits<double>::lowest();
  if (Status s = parse_into(flag, t.substr(0, at), a, lowest); !s) return s;
  return parse_into(flag, t.substr(at + 1), b, lowest);
}

// A number above 0 ("0" and "-1" refused).
cli::Take positive(const std::string& flag, double& out) {
  return [flag, &out](const std::string& v) -> Status {
    if (Status s = parse_into(flag, v, out, 0.0); !s) return s;
    return out > 0 ? Status{} : make_error(flag + ": '" + v + "' must be above 0");
  };
}

void declare(cli::Parser& cli, Args& a) {
  const double lowest = std::numeric_limits<double>::lowest();
  cli.positional("SOURCE", a.source, "map.toml (schema: data/maps/README.md) or .osm / .osm.bz2 / .osm.gz / .pbf");
  cli.option("-o,--out", a.out, "map.blob", "the map blob to write").required();
  cli.alias("--output", "--out");
  cli.option("--poster", a.poster, "FILE", "also the wall poster, .png or .pdf");
  cli.option("--dpi", a.dpi, "N", "the poster's resolution (default 150)", 1.0, 2400.0);
  cli.optional_value("--json", a.report, "FILE", "the compile report as JSON, to FILE or stdout");
  cli.alias("--report", "--json");
  cli.flag("--drop-unreachable", a.compile.drop_unreachable,
           "drop destinations the kept network cannot reach (else they are refused)");
  cli.option("--max-off-network", a.compile.max_off_network_m, "M",
             "how far (ground m) a destination may lie from a walkable way", 0.0);
  cli.option("--content-version", a.compile.content_version, "N", "the blob's content version (anti-downgrade)",
             std::uint64_t{0});
  cli.option("--board", "WxH", "OSM: the board's size in metres", [&a](const std::string& v) {
    return parse_pair("--board", v, 'x', a.osm.board.width_m, a.osm.board.height_m);
  });
  cli.option("--lower-edge", a.osm.board.lower_edge_m, "M", "OSM: the board's lower edge above the floor", lowest);
  cli.option("--rotation", a.osm.placement.rotation_deg, "DEG", "OSM: the map's rotation on the board", lowest);
  cli.option("--margin", a.osm.placement.margin_m, "M", "OSM: the margin around the map on the board", lowest);
  cli.option("--steps-weight", "W", "OSM: cost factor of steps", positive("--steps-weight", a.osm.steps_weight));
  cli.option("--road-weight", "W", "OSM: cost factor of roads", positive("--road-weight", a.osm.road_weight));
  cli.option("--here", "LAT,LON", "OSM: where the kiosk stands", [&a](const std::string& v) -> Status {
    double lat = 0, lon = 0;
    if (Status s = parse_pair("--here", v, ',', lat, lon); !s) return s;
    a.osm.here = OsmOptions::LatLon{lat, lon};
    return {};
  });
}

// Every output is checked before the work and all are replaced together after it: a bad
// --poster or --json path fails the run before anything, and no failure leaves a new blob
// beside an old poster.
int run(const Args& a, const cli::Parser& cli) {
  const bool report_to_file = a.report && !cli::is_stdout(*a.report);
  for (const std::string* path : {&a.out, &a.poster})
    if (auto s = path->empty() ? Status{} : check_output_path(*path); !s) return cli.fail(s.error().message);
  if (a.report)
    if (auto s = cli::check_output(*a.report); !s) return cli.fail(s.error().message);
  auto source = load_source(a.source, a.osm);
  if (!source) return cli.fail(source.error().message);
  auto compiled = compile_map(*source, a.compile);
  if (!compiled) return cli.fail(compiled.error().message);
  StagedOutputs outputs;
  Status staged = outputs.stage(a.out, compiled->blob);
  if (staged && report_to_file) staged = outputs.stage(*a.report, report_json(compiled->report));
  if (staged && !a.poster.empty()) {
    auto poster = render_poster(*source, *compiled, {a.poster, a.dpi});
    staged = poster ? outputs.stage(a.poster, std::span<const std::byte>(*poster)) : Status{poster.error()};
  }
  if (staged) staged = outputs.commit();
  if (!staged) return cli.fail(staged.error().message);
  const auto& r = compiled->report;
  if (a.report && !report_to_file)  // the report on stdout: the summary goes to stderr
    if (Status s = cli::write_output(*a.report, report_json(compiled->report)); !s) return cli.fail(s.error().message);
  std::fprintf(a.report && !report_to_file ? stderr : stdout,
               "mapc: %s: %zu nodes, %zu edges, %zu destinations (%zu unreachable dropped), "
               "1 board m = %.1f m -> %s (%zu bytes)\n",
               a.source.c_str(), r.nodes, r.edges, r.destinations.size() - r.unreachable.size(), r.unreachable.size(),
               r.ground_m_per_board_m, a.out.c_str(), compiled->blob.size());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Args args;
  cli::Parser cli("mapc", "the map compiler: SOURCE (map.toml or OpenStreetMap) -> map.blob, poster, report");
  declare(cli, args);
  if (auto exit = cli.parse(argc, argv)) return *exit;
  return run(args, cli);
}
