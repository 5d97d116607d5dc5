// performer: writes the synthetic guide capture session (the product's default content) and
// checks datasets, its own or real ones.
//
//   performer -o|--out DIR [--seed N] [--takes 15] [--fps 30] [--threads 2]
//   performer --check DIR|DATASET.toml [--json [FILE]] [--sheet out.png] [--captures-root DIR]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <iostream>
#include <string>

#include "cli/cli.hpp"
#include "cli/output.hpp"
#include "cli/progress.hpp"
#include "core/file_io.hpp"
#include "core/number_text.hpp"
#include "performer/check.hpp"
#include "performer/session.hpp"
#include "performer/sheet.hpp"

namespace {

struct Args {
  kiosk::performer::SessionOptions session;
  std::string check, sheet, captures_root;
  std::optional<std::string> json;  // --json [FILE]: "" is stdout
  kiosk::performer::SheetOptions sheet_options;
};

void declare(kiosk::cli::Parser& cli, Args& a) {
  cli.option("-o,--out", a.session.out_dir, "DIR", "write the synthetic capture session into DIR");
  cli.option("--seed", a.session.seed, "N", "the session's random seed", std::uint64_t{0});
  cli.option("--takes", a.session.takes, "N", "takes to write (default 15)", 1, 999);
  cli.option("--fps", a.session.fps, "FPS", "frame rate (default 30)", 10.0, 240.0);
  cli.option("--threads", a.session.threads, "N", "worker threads (default 2)", 0, 256);
  cli.option("--check", a.check, "DIR|DATASET.toml", "check a dataset (its own or a real one) instead");
  cli.optional_value("--json", a.json, "FILE", "--check: the report as JSON, to FILE or stdout");
  cli.option("--sheet", a.sheet, "FILE.png", "--check: also a contact sheet of the takes");
  cli.option("--sheet-columns", a.sheet_options.columns, "N", "contact sheet columns (default 8)", 1, 64);
  cli.option("--sheet-rows", a.sheet_options.max_rows, "N", "contact sheet rows at most (default 15)", 1, 1000);
  cli.option("--captures-root", a.captures_root, "DIR", "--check: where the dataset's capture files lie");
}

int run_check(const kiosk::cli::Parser& cli, const std::string& target, const std::optional<std::string>& json,
              const std::string& sheet, const std::string& captures_root,
              const kiosk::performer::SheetOptions& sheet_options) {
  namespace fs = std::filesystem;
  std::string toml = target;
  if (fs::is_directory(target)) toml = (fs::path(target) / "dataset.toml").string();
  if (!sheet.empty())
    if (auto s = kiosk::check_output_path(sheet); !s) return cli.fail(s.error().message);
  if (json)
    if (auto s = kiosk::cli::check_output(*json); !s) return cli.fail(s.error().message);
  kiosk::performer::CheckOptions options;
  options.load.captures_root = captures_root;
  options.keep_takes = !sheet.empty();
  auto result = kiosk::performer::check_dataset(toml, options);
  if (!result) return cli.fail(result.error().message);
  if (!sheet.empty()) {
    if (auto s = kiosk::performer::write_contact_sheet(sheet, result->dataset, result->takes, sheet_options); !s)
      return cli.fail(s.error().message);
  }
  if (json) {
    const std::string text = result->report.dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
    if (auto s = kiosk::cli::write_output(*json, text); !s) return cli.fail(s.error().message);
  }
  if (!json || !kiosk::cli::is_stdout(*json)) {
    const auto& r = result->report;
    std::printf(
        "%s: %d takes, %ld explain frames, foot slide %.3f cm, %ld joint-limit violations, "
        "contact max %.3f cm, %d far targets with a step (%d without)\n",
        toml.c_str(), r["takes"].get<int>(), r["explain_frames"].get<long>(), r["foot_slide_max_cm"].get<double>(),
        r["joint_limit_violations"].get<long>(), r["fingertip_board_contact_max_cm"].get<double>(),
        r["far_target_steps"].get<int>(), r["far_targets_without_step"].get<int>());
    const auto& v = r["view"];
    if (v.contains("error")) std::printf("view: not measured: %s\n", v["error"].get<std::string>().c_str());
    else
      std::printf(
          "view: route occluded %.3f median / %.3f p95 over takes, facing the visitor %.3f, body on board %.3f\n",
          v["route_occluded_share"]["median"].get<double>(), v["route_occluded_share"]["p95"].get<double>(),
          v["facing_visitor_share"]["all"].get<double>(), v["body_on_board_share"].get<double>());
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  kiosk::cli::Parser cli("performer",
                         "writes the synthetic guide capture session (the default content) or checks a dataset");
  declare(cli, a);
  if (auto exit = cli.parse(argc, argv)) return *exit;
  if (!a.check.empty()) {
    if (cli.given("--out")) return cli.usage_error("--check and --out are two modes: give one");
    return run_check(cli, a.check, a.json, a.sheet, a.captures_root, a.sheet_options);
  }
  if (a.session.out_dir.empty()) return cli.usage_error("--out DIR or --check DATASET is required");
  if (a.json || !a.sheet.empty() || !a.captures_root.empty())
    return cli.usage_error("--json, --sheet and --captures-root go with --check");
  const auto t0 = std::chrono::steady_clock::now();
  kiosk::cli::Progress progress("performer: takes");
  a.session.on_take = [&progress](int done, int total) { progress.update(done, total); };
  auto summary = kiosk::performer::write_session(a.session);
  progress.finish();
  if (!summary) return cli.fail(summary.error().message);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf(
      "performer: wrote %d takes, %ld frames (%ld explain, %d far targets reached after a step, %d stretched) to %s in "
      "%.1f s\n",
      summary->takes, summary->frames, summary->explain_frames_planned, summary->far_reaches_with_step,
      summary->far_reaches, a.session.out_dir.c_str(), s);
  return 0;
}
