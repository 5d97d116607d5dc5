#include "options.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "core/number_text.hpp"

namespace kiosk::preview {

namespace {

// "all" gives the paper's order, left to right: Fig. 2 (IK only), 3 (no correction), 4 (full).
std::optional<std::vector<planner::Variant>> parse_variants(const std::string& v) {
  using planner::Variant;
  if (v == "all") return std::vector<Variant>{Variant::kIkOnly, Variant::kNoCorrection, Variant::kFull};
  if (auto one = planner::parse_variant(v)) return std::vector<Variant>{*one};
  return std::nullopt;
}

// "X,Z" (or "WxH"): two strict numbers around `sep`.
Status parse_pair(const std::string& flag, const std::string& v, char sep, double& a, double& b, double min) {
  const auto at = v.find(sep);
  if (at == std::string::npos) return make_error(flag + ": '" + v + "' is not two numbers joined by '" + sep + "'");
  if (Status s = parse_into(flag, v.substr(0, at), a, min); !s) return s;
  return parse_into(flag, v.substr(at + 1), b, min);
}

Status parse_xz(const std::string& flag, const std::string& v, Eigen::Vector2f& out) {
  double x = 0, z = 0;
  if (Status s = parse_pair(flag, v, ',', x, z, -1e6); !s) return s;
  out = Eigen::Vector2f(static_cast<float>(x), static_cast<float>(z));
  return {};
}

Status parse_size(const std::string& flag, const std::string& v, Options& a) {
  const auto at = v.find('x');
  if (at == std::string::npos) return make_error(flag + ": '" + v + "' is not WxH");
  if (Status s = parse_into(flag, v.substr(0, at), a.width, 16, 8192); !s) return s;
  return parse_into(flag, v.substr(at + 1), a.height, 16, 8192);
}

// "a,b,c": non-empty items.
Status parse_list(const std::string& flag, const std::string& v, std::vector<std::string>& out) {
  out.clear();
  std::size_t from = 0;
  while (from <= v.size()) {
    const std::size_t comma = std::min(v.find(',', from), v.size());
    if (comma == from) return make_error(flag + ": '" + v + "' has an empty item");
    out.push_back(v.substr(from, comma - from));
    from = comma + 1;
  }
  return {};
}

template <class F>
cli::Take into(F f) {
  return [f](const std::string& v) { return f(v); };
}

}  // namespace

void declare_options(cli::Parser& cli, Options& a) {
  cli.option("-o,--out", a.out, "DIR", "where the frames, contact.png and preview.mp4 go").required();
  cli.option("--motion", a.motion, "M", "route mode: the motion blob");
  cli.option("--map", a.map, "P", "route mode: the map blob");
  cli.option("--from", a.from, "A", "route mode: where the route starts (default \"here\")");
  cli.option("--to", a.to, "B", "route mode: the destination (id, English or Japanese name, alias)");
  cli.option("--visitor", "X,Z", "route mode: where the visitor stands (default: board centre, 1.5 m out)",
             into([&a](const std::string& v) {
               Eigen::Vector2f xz;
               if (Status s = parse_xz("--visitor", v, xz); !s) return s;
               a.visitor_xz = xz;
               return Status{};
             }));
  cli.option("--variant", "full|no-correction|ik-only|all", "route mode: which variants, side by side",
             into([&a](const std::string& v) {
               auto variants = parse_variants(v);
               if (!variants) return Status{make_error("--variant " + v + ": not full, no-correction, ik-only or all")};
               a.variants = *variants;
               return Status{};
             }));
  cli.option("--voice", a.voice, "NAME|none", "route mode: espeak-ng voice of the legs (default en-us)");
  cli.option("--rate", a.rate_wpm, "WPM", "route mode: speech rate (default 160)", 40, 400);
  cli.choice("--body-over-board", a.body_over_board, {"solid", "light", "outline"},
             "route modes: the guide's body over the board (default solid; the pointing arm stays solid)");
  cli.flag("--route-over-body", a.route_over_body, "route modes: the route drawn again over the body");
  cli.option("--sheet", "B,B,...", "sheet mode: one row per destination and visitor, into DIR/sheet.png",
             into([&a](const std::string& v) { return parse_list("--sheet", v, a.sheet_to); }));
  cli.repeated("--sheet-visitor", "X,Z", "sheet mode: a visitor position (repeat; default two)",
               into([&a](const std::string& v) {
                 Eigen::Vector2f xz;
                 if (Status s = parse_xz("--sheet-visitor", v, xz); !s) return s;
                 a.sheet_visitors_xz.push_back(xz);
                 return Status{};
               }));
  cli.option("--sheet-frames", a.sheet_frames, "N", "sheet mode: frames per row, spread over the tracing (default 4)",
             1, 16);
  cli.option("--bvh", a.bvh, "FILE", "clip mode: play a raw BVH capture instead of a route");
  cli.option("--at", "X,Z", "clip mode: where the clip stands",
             into([&a](const std::string& v) { return parse_xz("--at", v, a.stage.at_xz); }));
  cli.option("--yaw", "DEG", "clip mode: the clip's turn", into([&a](const std::string& v) {
               double yaw = 0;
               if (Status s = parse_into("--yaw", v, yaw, -360.0, 360.0); !s) return s;
               a.stage.yaw_deg = static_cast<float>(yaw);
               return Status{};
             }));
  cli.option("--scale", "S", "clip mode: file units to metres", into([&a](const std::string& v) {
               if (Status s = parse_into("--scale", v, a.stage.scale, 0.0, 1e6); !s) return s;
               return a.stage.scale > 0 ? Status{} : make_error("--scale: '" + v + "' must be above 0");
             }));
  cli.option("--poster", a.poster, "PNG", "the map poster behind the guide");
  cli.option("--size", "WxH", "frame size (default 960x540)",
             into([&a](const std::string& v) { return parse_size("--size", v, a); }));
  cli.option("--every", a.every, "N", "render every N-th frame", 1, 1000000);
  cli.option("--max-frames", a.max_frames, "N", "stop after N frames (0: all)", 0);
  cli.note("A, B: \"here\", a destination id, or its English or Japanese name or alias.");
}

Status check_modes(const cli::Parser& cli, const Options& a) {
  const bool route_option = cli.given("--motion") || cli.given("--map") || cli.given("--from") || cli.given("--to") ||
                            cli.given("--variant") || cli.given("--voice") || cli.given("--rate") ||
                            cli.given("--body-over-board") || cli.given("--route-over-body") || cli.given("--sheet");
  if (!a.bvh.empty() && route_option)
    return make_error(
        "--bvh plays a clip: it takes no --motion/--map/--from/--to/--variant/--voice/--rate/--body-over-board/"
        "--route-over-body/--sheet");
  const bool sheet_option = cli.given("--sheet-visitor") || cli.given("--sheet-frames");
  if (!a.sheet_mode() && sheet_option) return make_error("--sheet-visitor and --sheet-frames go with --sheet");
  if (a.sheet_mode() && (cli.given("--to") || cli.given("--visitor")))
    return make_error("--sheet names the destinations and --sheet-visitor the visitors: no --to or --visitor");
  if (a.route_mode() && (a.motion.empty() || a.map.empty() || (a.to.empty() && !a.sheet_mode())))
    return make_error("--motion, --map and --to (or --sheet) are required (or --bvh)");
  return {};
}

}  // namespace kiosk::preview
