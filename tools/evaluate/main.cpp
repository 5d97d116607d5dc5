// evaluate: the paper's comparison (Fig. 2–4) in numbers. Runs N routes between random
// destinations × K visitor positions for each variant and reports, per variant, how well the
// fingertip follows the route, how the body copes (over-extension, joint limits, the wall,
// root travel toward far targets, transition speed, foot slide) and how long planning takes.
//
//   evaluate --motion M --map P [--routes N] [--visitors K] [--seed S] [--variant V|all] [--json out.json]
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "core/file_io.hpp"
#include "core/number_text.hpp"
#include "map/map_view.hpp"
#include "metrics.hpp"
#include "motion/motion_database.hpp"
#include "planner/guide_player.hpp"
#include "planner/route_explanation.hpp"
#include "scenarios.hpp"
#include "view_metrics.hpp"

namespace {

using namespace kiosk;

struct Args {
  std::string motion, map, json, variant = "all";
  int routes = 20, visitors = 3;
  std::uint64_t seed = 1;
  double added_speed = planner::PlayerSettings{}.max_added_speed_rad_s;
};

int usage(const std::string& why) {
  std::fprintf(stderr,
               "evaluate: %s\nusage: evaluate --motion M --map P [--routes N] [--visitors K] [--seed S] "
               "[--variant full|no-correction|ik-only|all] [--max-added-speed RAD_S] [--json out.json]\n",
               why.c_str());
  return 2;
}

// A failure of the run itself (a file missing or refused): exit 1, not the usage's 2.
int fail(const std::string& why) {
  std::fprintf(stderr, "evaluate: %s\n", why.c_str());
  return 1;
}

// Numbers are parsed strictly (runtime/core/number_text.hpp): "1e3" routes or seed "abc" used
// to become 1 and 0; an unknown variant used to run none and exit 0.
Status parse(int argc, char** argv, Args& a) {
  for (int i = 1; i < argc; i += 2) {
    std::string k = argv[i];
    if (i + 1 >= argc) return make_error(k + " needs a value");
    std::string v = argv[i + 1];
    Status s;
    if (k == "--motion") a.motion = v;
    else if (k == "--map") a.map = v;
    else if (k == "--json") a.json = v;
    else if (k == "--variant") a.variant = v;
    else if (k == "--routes") s = parse_into(k, v, a.routes, 1, 100000);
    else if (k == "--visitors") s = parse_into(k, v, a.visitors, 1, 1000);
    else if (k == "--max-added-speed") s = parse_into(k, v, a.added_speed, 0.0, 1000.0);
    else if (k == "--seed") {
      auto seed = parse_unsigned(k, v);
      if (seed) a.seed = *seed;
      else s = seed.error();
    } else return make_error("unknown option " + k);
    if (!s) return s;
  }
  if (a.motion.empty() || a.map.empty()) return make_error("--motion and --map are required");
  if (a.variant != "all" && !planner::parse_variant(a.variant))
    return make_error("--variant " + a.variant + ": not full, no-correction, ik-only or all");
  return {};
}

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// This thread's CPU time: planning time that other processes on a shared machine do not inflate.
double thread_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// One route for one visitor: play it to the end (or 90 s), then a second of idle.
void run_case(planner::GuidePlayer& player, evaluate::VariantMetrics& metrics, evaluate::ViewMetrics& view,
              const planner::RouteExplanation& route, const Eigen::Vector3f& visitor) {
  auto t0 = std::chrono::steady_clock::now();
  double cpu0 = thread_cpu_s();
  if (!player.start_route(route.segments.segments, visitor)) return;
  metrics.add_plan_seconds(seconds_since(t0), thread_cpu_s() - cpu0);
  player.tick(visitor);
  metrics.begin_route(player, route);
  metrics.add_tick(player);
  view.begin_route(route, visitor);
  view.add_tick(player);
  for (int tick = 0; tick < 90 * 30 && player.explaining(); ++tick) {
    std::size_t planned = player.planned_legs();
    auto t = std::chrono::steady_clock::now();
    double cpu = thread_cpu_s();
    player.plan_ahead();
    if (player.planned_legs() > planned) metrics.add_plan_seconds(seconds_since(t), thread_cpu_s() - cpu);
    player.tick(visitor);
    metrics.add_tick(player);
    view.add_tick(player);
  }
  view.end_route();
  for (int tick = 0; tick < 30; ++tick) {
    player.tick(visitor);
    metrics.add_tick(player);
  }
}

// After the routes (so that their numbers do not change): the guide greets each visitor, 3 s
// of the "greet" state from where it stands, then idles again.
Status run_greetings(planner::GuidePlayer& player, evaluate::ViewMetrics& view,
                     const std::vector<Eigen::Vector3f>& visitors) {
  std::string idle(player.set_state());
  for (const auto& visitor : visitors) {
    if (Status s = player.play_state("greet"); !s) return s;
    for (int tick = 0; tick < 3 * 30; ++tick) {
      player.tick(visitor);
      if (player.current_state() == "greet") view.add_greet_tick(player, visitor);
    }
    if (Status s = player.play_state(idle); !s) return s;
    for (int tick = 0; tick < 30; ++tick) player.tick(visitor);
  }
  return {};
}

// The README's table: one line per variant.
void print_table(const nlohmann::json& report) {
  std::printf("%-14s %10s %8s %9s %10s %6s %7s %10s %9s %15s %7s %8s\n", "variant", "tip med mm", "p95 mm", "over-ext",
              "travel m", "wall", "limits", "speed x", "slide cm", "occluded med/95", "facing", "on board");
  for (const auto& [name, v] : report["variants"].items())
    std::printf("%-14s %10.1f %8.1f %9.3f %10.2f %6d %7d %10.2f %9.2f %7.3f/%-7.3f %7.3f %8.3f\n", name.c_str(),
                v["fingertip_error_mm"]["median"].get<double>(), v["fingertip_error_mm"]["p95"].get<double>(),
                v["overextended_share"].get<double>(), v["root_travel_far_m"].get<double>(),
                v["wall_penetrations"].get<int>(), v["joint_limit_violations"].get<int>(),
                v["transition_speed_ratio"].get<double>(), v["foot_slide_max_cm"].get<double>(),
                v["view"]["route_occluded_share"]["median"].get<double>(),
                v["view"]["route_occluded_share"]["p95"].get<double>(),
                v["view"]["facing_visitor_share"]["all"].get<double>(), v["view"]["body_on_board_share"].get<double>());
}

}  // namespace

int main(int argc, char** argv) {
  Args args;
  if (Status s = parse(argc, argv, args); !s) return usage(s.error().message);
  if (!args.json.empty())
    if (Status s = check_output_path(args.json); !s) return fail(s.error().message);
  auto db = motion::MotionDatabase::open_file(args.motion);
  if (!db) return fail(db.error().message);
  auto map = map::MapFile::open(args.map);
  if (!map) return fail(map.error().message);
  if (Status same = planner::check_same_board(map->view(), *db); !same) return fail(same.error().message);
  auto routes = evaluate::make_routes(map->view(), args.routes, args.seed);
  if (!routes) return fail(routes.error().message);
  auto visitors = evaluate::make_visitors(map->view(), args.visitors, args.seed);
  double captured_p99 = evaluate::captured_speed_p99(*db);

  nlohmann::json report = {{"routes", routes->size()},
                           {"visitors", visitors.size()},
                           {"seed", args.seed},
                           {"captured_speed_p99_rad_s", captured_p99},
                           {"variants", nlohmann::json::object()}};
  for (auto variant : {planner::Variant::kFull, planner::Variant::kNoCorrection, planner::Variant::kIkOnly}) {
    std::string name(planner::variant_name(variant));
    if (args.variant != "all" && args.variant != name) continue;
    planner::PlayerSettings settings;
    settings.variant = variant;
    settings.seed = args.seed;
    settings.max_added_speed_rad_s = static_cast<float>(args.added_speed);
    auto player = planner::GuidePlayer::create(*db, settings);
    if (!player) return fail(player.error().message);
    evaluate::VariantMetrics metrics(*db, (*player)->arm());
    auto view = evaluate::ViewMetrics::make(*db, **player, settings.visitor_eye_height_m);
    if (!view) return fail(view.error().message);
    for (const auto& c : *routes)
      for (const auto& visitor : visitors) run_case(**player, metrics, *view, c.route, visitor);
    auto greet = db->find_state("greet");
    bool greets = greet && !greet->graph_frames.empty();
    if (greets)
      if (Status s = run_greetings(**player, *view, visitors); !s) return fail(s.error().message);
    report["variants"][name] = metrics.report(captured_p99);
    report["variants"][name]["view"] = view->report();
  }
  if (args.json.empty()) {
    std::cout << report.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
    return 0;
  }
  if (Status s =
          write_file_atomic(args.json, report.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
      !s)
    return fail(s.error().message);
  print_table(report);
  return 0;
}
