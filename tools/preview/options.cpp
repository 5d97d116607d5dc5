#include "options.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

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

}  // namespace

Result<Options> parse_options(int argc, char** argv) {
  Options a;
  bool route_option = false;
  for (int i = 1; i < argc; ++i) {
    const std::string k = argv[i];
    if (i + 1 >= argc) return bad(k + " needs a value");
    const std::string v = argv[++i];
    const char* c = v.c_str();
    float x = 0, z = 0;
    if (k == "--bvh") a.bvh = v;
    else if (k == "--poster") a.poster = v;
    else if (k == "--out") a.out = v;
    else if (k == "--motion") a.motion = v, route_option = true;
    else if (k == "--map") a.map = v, route_option = true;
    else if (k == "--from") a.from = v, route_option = true;
    else if (k == "--to") a.to = v, route_option = true;
    else if (k == "--visitor" && std::sscanf(c, "%f,%f", &x, &z) == 2) a.visitor_xz = Eigen::Vector2f(x, z);
    else if (k == "--variant") {
      auto variants = parse_variants(v);
      if (!variants) return bad("--variant " + v + ": not full, no-correction, ik-only or all");
      a.variants = *variants, route_option = true;
    } else if (k == "--voice") a.voice = v, route_option = true;
    else if (k == "--rate") a.rate_wpm = std::atoi(c), route_option = true;
    else if (k == "--at" && std::sscanf(c, "%f,%f", &a.stage.at_xz.x(), &a.stage.at_xz.y()) == 2) {
    } else if (k == "--yaw") a.stage.yaw_deg = std::strtof(c, nullptr);
    else if (k == "--scale") a.stage.scale = std::strtod(c, nullptr);
    else if (k == "--size" && std::sscanf(c, "%dx%d", &a.width, &a.height) == 2 && a.width > 0 && a.height > 0) {
    } else if (k == "--every") a.every = std::max(1, std::atoi(c));
    else if (k == "--max-frames") a.max_frames = std::atoi(c);
    else return bad("bad option " + k + " " + v);
  }
  if (a.out.empty()) return bad("--out is required");
  if (!a.bvh.empty() && route_option)
    return bad("--bvh plays a clip: it takes no --motion/--map/--from/--to/--variant/--voice/--rate");
  if (a.route_mode() && (a.motion.empty() || a.map.empty() || a.to.empty()))
    return bad("--motion, --map and --to are required (or --bvh)");
  return a;
}

}  // namespace kiosk::preview
