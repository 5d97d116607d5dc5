// performer: writes the synthetic guide capture session (the product's default content) and
// checks datasets, its own or real ones.
//
//   performer --out DIR [--seed N] [--takes 15] [--fps 30] [--threads 2]
//   performer --check DIR|DATASET.toml [--json] [--sheet out.png] [--captures-root DIR]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

#include "core/file_io.hpp"
#include "core/number_text.hpp"
#include "performer/check.hpp"
#include "performer/session.hpp"
#include "performer/sheet.hpp"

namespace {

int usage() {
  std::fprintf(
      stderr,
      "usage: performer --out DIR [--seed N] [--takes 15] [--fps 30] [--threads 2]\n"
      "       performer --check DIR|DATASET.toml [--json] [--sheet out.png [--sheet-columns 8] [--sheet-rows 15]]\n"
      "                 [--captures-root DIR]\n");
  return 2;
}

// Strict numbers (runtime/core/number_text.hpp): a negative or partly read count is refused
// with its option named, instead of being cast into the session.
bool number_option(const std::string& a, const char* v, kiosk::performer::SessionOptions& session,
                   kiosk::performer::SheetOptions& sheet) {
  kiosk::Status s;
  if (a == "--seed") {
    auto seed = kiosk::parse_unsigned(a, v);
    if (seed) session.seed = *seed;
    else s = seed.error();
  } else if (a == "--takes") s = kiosk::parse_into(a, v, session.takes, 1, 999);
  else if (a == "--fps") s = kiosk::parse_into(a, v, session.fps, 10.0, 240.0);
  else if (a == "--threads") s = kiosk::parse_into(a, v, session.threads, 0, 256);
  else if (a == "--sheet-columns") s = kiosk::parse_into(a, v, sheet.columns, 1, 64);
  else if (a == "--sheet-rows") s = kiosk::parse_into(a, v, sheet.max_rows, 1, 1000);
  else return false;
  if (!s) std::fprintf(stderr, "performer: %s\n", s.error().message.c_str());
  return s.ok();
}

bool is_number_option(const std::string& a) {
  return a == "--seed" || a == "--takes" || a == "--fps" || a == "--threads" || a == "--sheet-columns" ||
         a == "--sheet-rows";
}

int run_check(const std::string& target, bool json, const std::string& sheet, const std::string& captures_root,
              const kiosk::performer::SheetOptions& sheet_options) {
  namespace fs = std::filesystem;
  std::string toml = target;
  if (fs::is_directory(target)) toml = (fs::path(target) / "dataset.toml").string();
  if (!sheet.empty())
    if (auto s = kiosk::check_output_path(sheet); !s) {
      std::fprintf(stderr, "performer: %s\n", s.error().message.c_str());
      return 1;
    }
  kiosk::performer::CheckOptions options;
  options.load.captures_root = captures_root;
  options.keep_takes = !sheet.empty();
  auto result = kiosk::performer::check_dataset(toml, options);
  if (!result) {
    std::fprintf(stderr, "performer: %s\n", result.error().message.c_str());
    return 1;
  }
  if (!sheet.empty()) {
    if (auto s = kiosk::performer::write_contact_sheet(sheet, result->dataset, result->takes, sheet_options); !s) {
      std::fprintf(stderr, "performer: %s\n", s.error().message.c_str());
      return 1;
    }
  }
  if (json) {
    std::cout << result->report.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
  } else {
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
  kiosk::performer::SessionOptions session;
  std::string check, sheet, captures_root;
  bool json = false;
  kiosk::performer::SheetOptions sheet_options;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out" && i + 1 < argc) session.out_dir = argv[++i];
    else if (a == "--check" && i + 1 < argc) check = argv[++i];
    else if (a == "--sheet" && i + 1 < argc) sheet = argv[++i];
    else if (a == "--captures-root" && i + 1 < argc) captures_root = argv[++i];
    else if (a == "--json") json = true;
    else if (is_number_option(a) && i + 1 < argc) {
      if (!number_option(a, argv[++i], session, sheet_options)) return 2;
    } else return usage();
  }
  if (!check.empty()) return run_check(check, json, sheet, captures_root, sheet_options);
  if (session.out_dir.empty()) return usage();
  const auto t0 = std::chrono::steady_clock::now();
  auto summary = kiosk::performer::write_session(session);
  if (!summary) {
    std::fprintf(stderr, "performer: %s\n", summary.error().message.c_str());
    return 1;
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf(
      "performer: wrote %d takes, %ld frames (%ld explain, %d far targets reached after a step, %d stretched) to %s in "
      "%.1f s\n",
      summary->takes, summary->frames, summary->explain_frames_planned, summary->far_reaches_with_step,
      summary->far_reaches, session.out_dir.c_str(), s);
  return 0;
}
