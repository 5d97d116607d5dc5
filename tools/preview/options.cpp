#include "options.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "core/number_text.hpp"

namespace kiosk::preview {

const char* const kUsage =
    "usage: preview --motion M --map P --from A --to B [--visitor X,Z]\n"
    "               [--variant full|no-correction|ik-only|all] [--poster PNG]\n"
    "               [--voice NAME|none] [--rate WPM]\n"
    "               [--size WxH] [--every N] [--max-frames N] --out DIR\n"
    "       preview --bvh FILE [--poster PNG] [--at X,Z] [--yaw DEG] [--scale S]\n"
    "               [--size WxH] [--every N] [--max-frames N] --out DIR\n"
    "  A, B: \"here\", a destination id, or its English or Japanese name or alias\n";

namespace {

Error bad(const std::string& why) { return make_error("preview: " + why + "\n" + kUsage); }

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

// The options with a number, each parsed strictly with its range (negative rates, counts and
// scales used to pass; "--every abc" became 1).
Status numeric_option(const std::string& k, const std::string& v, Options& a, bool& route_option) {
  if (k == "--visitor") {
    Eigen::Vector2f xz;
    if (Status s = parse_xz(k, v, xz); !s) return s;
    a.visitor_xz = xz;
    return {};
  }
  if (k == "--rate") return route_option = true, parse_into(k, v, a.rate_wpm, 40, 400);
  if (k == "--at") return parse_xz(k, v, a.stage.at_xz);
  if (k == "--yaw") {
    double yaw = 0;
    if (Status s = parse_into(k, v, yaw, -360.0, 360.0); !s) return s;
    a.stage.yaw_deg = static_cast<float>(yaw);
    return {};
  }
  if (k == "--scale") {
    if (Status s = parse_into(k, v, a.stage.scale, 0.0, 1e6); !s) return s;
    return a.stage.scale > 0 ? Status{} : make_error(k + ": '" + v + "' must be above 0");
  }
  if (k == "--size") return parse_size(k, v, a);
  if (k == "--every") return parse_into(k, v, a.every, 1, 1000000);
  if (k == "--max-frames") return parse_into(k, v, a.max_frames, 0);
  return make_error("bad option " + k + " " + v);
}

}  // namespace

Result<Options> parse_options(int argc, char** argv) {
  Options a;
  bool route_option = false;
  for (int i = 1; i < argc; ++i) {
    const std::string k = argv[i];
    if (i + 1 >= argc) return bad(k + " needs a value");
    const std::string v = argv[++i];
    if (k == "--bvh") a.bvh = v;
    else if (k == "--poster") a.poster = v;
    else if (k == "--out") a.out = v;
    else if (k == "--motion") a.motion = v, route_option = true;
    else if (k == "--map") a.map = v, route_option = true;
    else if (k == "--from") a.from = v, route_option = true;
    else if (k == "--to") a.to = v, route_option = true;
    else if (k == "--variant") {
      auto variants = parse_variants(v);
      if (!variants) return bad("--variant " + v + ": not full, no-correction, ik-only or all");
      a.variants = *variants, route_option = true;
    } else if (k == "--voice") a.voice = v, route_option = true;
    else if (Status s = numeric_option(k, v, a, route_option); !s) return bad(s.error().message);
  }
  if (a.out.empty()) return bad("--out is required");
  if (!a.bvh.empty() && route_option)
    return bad("--bvh plays a clip: it takes no --motion/--map/--from/--to/--variant/--voice/--rate");
  if (a.route_mode() && (a.motion.empty() || a.map.empty() || a.to.empty()))
    return bad("--motion, --map and --to are required (or --bvh)");
  return a;
}

}  // namespace kiosk::preview
