// evaluate: the paper's comparison (Fig. 2–4) in numbers. Runs N routes between random
// destinations × K visitor positions for each variant and reports, per variant, how well the
// fingertip follows the route, how the body copes (over-extension, joint limits, the wall,
// root travel toward far targets, transition speed, foot slide) and how long planning takes.
//
//   evaluate --motion M [--motion M2 ...] [--content-seeds 7,8-10 [--content-takes T]] --map P
//            [--routes N] [--visitors K] [--seed S] [--variant V|all] [--json [FILE]]
// Without --json a table, one line per variant; --json: the report as JSON on stdout, or in FILE
// (and the table on stdout). With several capture sets (more than one --motion, or performer
// seeds built here: capture_sets.hpp) a table per set, the report's "capture_sets" (one report
// each) and "worst" (each measure's worst over the sets, per variant).
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <optional>
#include <nlohmann/json.hpp>
#include <string>

#include "cli/cli.hpp"
#include "cli/output.hpp"
#include "cli/progress.hpp"
#include "core/file_io.hpp"
#include "core/number_text.hpp"
#include "map/map_view.hpp"
#include "metrics.hpp"
#include "motion/motion_database.hpp"
#include "planner/guide_player.hpp"
#include "planner/route_explanation.hpp"
#include "capture_sets.hpp"
#include "character/character_view.hpp"
#include "character_metrics.hpp"
#include "scenarios.hpp"
#include "view_metrics.hpp"

namespace {

using namespace kiosk;

struct Args {
  std::vector<std::string> motions;
  std::string map, variant = "all", content_seeds;
  int content_takes = 15;
  std::string character;            // --character C.blob: the fingertip table for it too
  std::optional<std::string> json;  // --json [FILE]: "" is stdout
  int routes = 20, visitors = 3;
  std::uint64_t seed = 1;
  double added_speed = planner::PlayerSettings{}.max_added_speed_rad_s;
  double jump_reaim = planner::PlayerSettings{}.jump_reaim_s;
};

// Numbers are parsed strictly (runtime/core/number_text.hpp): "1e3" routes or seed "abc" used
// to become 1 and 0; an unknown variant used to run none and exit 0.
void declare(cli::Parser& cli, Args& a) {
  cli.repeated("--motion", a.motions, "M", "a motion blob (repeat it for several capture sets)");
  cli.option("--content-seeds", a.content_seeds, "LIST",
             "also build a capture set per performer seed (\"7,8,11\" or \"7-16\") with performer and mgc, in a "
             "temporary folder");
  cli.option("--content-takes", a.content_takes, "T",
             "takes per built capture set (default 15, as the default content)", 1, 200);
  cli.option("--map", a.map, "P", "the map blob").required();
  cli.option("--character", a.character, "C.blob",
             "also the fingertip table of this compiled character (tools/charc), retargeted every tick");
  cli.option("--routes", a.routes, "N", "routes between random destinations (default 20)", 1, 100000);
  cli.option("--visitors", a.visitors, "K", "visitor positions per route (default 3)", 1, 1000);
  cli.option("--seed", a.seed, "S", "random seed (default 1)", std::uint64_t{0});
  cli.choice("--variant", a.variant, {"full", "no-correction", "ik-only", "all"}, "which variants (default all)");
  cli.option("--max-added-speed", a.added_speed, "RAD_S",
             "the player's max_added_speed_rad_s (0: the corrections' steps are not blended)", 0.0, 1000.0);
  cli.option("--jump-reaim", a.jump_reaim, "S", "the player's jump_reaim_s (default 0: off)", 0.0, 10.0);
  cli.optional_value("--json", a.json, "FILE", "the report as JSON, to FILE (and the table) or stdout");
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
              const planner::RouteExplanation& route, const Eigen::Vector3f& visitor,
              evaluate::CharacterMetrics* character) {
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
    if (character) character->add_tick(player, route);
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
  for (const auto& [name, v] : report["variants"].items())
    if (v.contains("character"))
      std::printf(
          "%-14s %10.1f %8.1f   (the character: fingertip med / p95 mm; to the capture's med %.2f max %.2f mm)\n",
          (name + "+char").c_str(), v["character"]["fingertip_error_mm"]["median"].get<double>(),
          v["character"]["fingertip_error_mm"]["p95"].get<double>(),
          v["character"]["fit_error_mm"]["median"].get<double>(), v["character"]["fit_error_mm"]["max"].get<double>());
}

// Each measure's worst over the capture sets, per variant, and the set it came from.
void print_worst(const nlohmann::json& worst) {
  std::printf("\nworst over the capture sets\n");
  for (const auto& [variant, measures] : worst.items()) {
    std::printf("%s\n", variant.c_str());
    for (const auto& [name, m] : measures.items())
      std::printf("  %-24s %10.3f  %s\n", name.c_str(), m["value"].get<double>(), m["set"].get<std::string>().c_str());
  }
}

// One capture set: every variant's numbers, as one report.
// `character_view` (may be null): also its fingertip table, retargeted from each variant's pose.
Result<nlohmann::json> evaluate_set(const Args& args, const motion::MotionDatabase& db, const map::MapFile& map,
                                    const character::CharacterView* character_view, cli::Progress& progress,
                                    long& cases_done, long cases_total) {
  if (Status same = planner::check_same_board(map.view(), db); !same) return same.error();
  auto routes = evaluate::make_routes(map.view(), args.routes, args.seed);
  if (!routes) return routes.error();
  auto visitors = evaluate::make_visitors(map.view(), args.visitors, args.seed);
  double captured_p99 = evaluate::captured_speed_p99(db);
  nlohmann::json report = {{"routes", routes->size()},
                           {"visitors", visitors.size()},
                           {"seed", args.seed},
                           {"captured_speed_p99_rad_s", captured_p99},
                           {"variants", nlohmann::json::object()}};
  for (auto variant : planner::all_variants()) {
    std::string name(planner::variant_name(variant));
    if (args.variant != "all" && args.variant != name) continue;
    planner::PlayerSettings settings;
    settings.variant = variant;
    settings.seed = args.seed;
    settings.max_added_speed_rad_s = static_cast<float>(args.added_speed);
    settings.jump_reaim_s = static_cast<float>(args.jump_reaim);
    auto player = planner::GuidePlayer::create(db, settings);
    if (!player) return player.error();
    evaluate::VariantMetrics metrics(db, (*player)->arm());
    auto view = evaluate::ViewMetrics::make(db, **player, settings.visitor_eye_height_m);
    if (!view) return view.error();
    std::unique_ptr<evaluate::CharacterMetrics> character;
    if (character_view) {
      auto r = character::Retargeter::create(*character_view, db.skeleton(), db.fingertip_joint());
      if (!r) return make_error(args.character + ": " + r.error().message);
      character = std::make_unique<evaluate::CharacterMetrics>(std::move(*r));
    }
    for (const auto& c : *routes)
      for (const auto& visitor : visitors) {
        run_case(**player, metrics, *view, c.route, visitor, character.get());
        progress.update(++cases_done, cases_total);
      }
    auto greet = db.find_state("greet");
    if (greet && !greet->graph_frames.empty())
      if (Status s = run_greetings(**player, *view, visitors); !s) return s.error();
    report["variants"][name] = metrics.report(captured_p99);
    report["variants"][name]["view"] = view->report();
    if (character) report["variants"][name]["character"] = character->report();
  }
  return report;
}

// The sets named on the command line, then one per performer seed (built into `scratch`).
Result<std::vector<evaluate::CaptureSet>> capture_sets(const Args& args) {
  std::vector<evaluate::CaptureSet> sets;
  for (const auto& m : args.motions) sets.push_back({m, m});
  if (!args.content_seeds.empty()) {
    auto seeds = evaluate::parse_seed_list(args.content_seeds);
    if (!seeds) return seeds.error();
    for (std::uint64_t s : *seeds) sets.push_back({"performer seed " + std::to_string(s), "", s, false});
  }
  if (sets.empty()) return make_error("give a motion blob (--motion M) or performer seeds (--content-seeds LIST)");
  return sets;
}

}  // namespace

int main(int argc, char** argv) {
  Args args;
  cli::Parser cli("evaluate", "the paper's comparison (Fig. 2-4) in numbers, per variant");
  declare(cli, args);
  if (auto exit = cli.parse(argc, argv)) return *exit;
  const auto fail = [&cli](const std::string& why) { return cli.fail(why); };
  if (args.json)
    if (Status s = cli::check_output(*args.json); !s) return fail(s.error().message);
  auto sets = capture_sets(args);
  if (!sets) return fail(sets.error().message);
  auto map = map::MapFile::open(args.map);
  if (!map) return fail(map.error().message);
  std::optional<MappedFile> character_file;
  std::optional<character::CharacterView> character_view;
  if (!args.character.empty()) {
    auto file = MappedFile::open(args.character);
    if (!file) return fail(file.error().message);
    character_file = std::move(*file);
    auto view = character::CharacterView::open(character_file->bytes(), args.character);
    if (!view) return fail(view.error().message);
    character_view = std::move(*view);
  }
  std::optional<evaluate::ScratchFolder> scratch;
  const long variant_count = args.variant == "all" ? static_cast<long>(planner::all_variants().size()) : 1;
  const long cases_total = static_cast<long>(sets->size()) * variant_count * args.routes * args.visitors;
  long cases_done = 0;
  cli::Progress progress("evaluate");
  std::vector<nlohmann::json> reports;
  std::vector<std::string> names;
  for (auto& set : *sets) {
    if (set.motion.empty()) {
      if (!scratch) {
        auto folder = evaluate::ScratchFolder::make();
        if (!folder) return fail(folder.error().message);
        scratch.emplace(std::move(*folder));
      }
      if (Status s = evaluate::build_capture_set(set, args.content_takes, scratch->path()); !s)
        return fail(s.error().message);
    }
    auto db = motion::MotionDatabase::open_file(set.motion);
    if (!db) return fail(db.error().message);
    auto report =
        evaluate_set(args, *db, *map, character_view ? &*character_view : nullptr, progress, cases_done, cases_total);
    if (!report) return fail(set.name + ": " + report.error().message);
    (*report)["capture_set"] = set.name;
    reports.push_back(std::move(*report));
    names.push_back(set.name);
  }
  progress.finish();
  nlohmann::json out;
  if (reports.size() == 1) {
    out = reports.front();
  } else {
    out = {{"capture_sets", reports}, {"worst", evaluate::worst_of(names, reports)}};
  }
  if (args.json)
    if (Status s = cli::write_output(*args.json, out.dump(2, ' ', false, nlohmann::json::error_handler_t::replace)); !s)
      return fail(s.error().message);
  if (!args.json || !cli::is_stdout(*args.json)) {
    for (std::size_t i = 0; i < reports.size(); ++i) {
      if (reports.size() > 1) std::printf("%s%s\n", i ? "\n" : "", names[i].c_str());
      print_table(reports[i]);
    }
    if (reports.size() > 1) print_worst(out["worst"]);
  }
  return 0;
}
