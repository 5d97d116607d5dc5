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

bool parse_number(const char* s, double& out) {
  char* end = nullptr;
  out = std::strtod(s, &end);
  return end && *end == '\0' && end != s;
}

int run_check(const std::string& target, bool json, const std::string& sheet, const std::string& captures_root,
              const kiosk::performer::SheetOptions& sheet_options) {
  namespace fs = std::filesystem;
  std::string toml = target;
  if (fs::is_directory(target)) toml = (fs::path(target) / "dataset.toml").string();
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
    std::cout << result->report.dump(2) << "\n";
  } else {
    const auto& r = result->report;
    std::printf(
        "%s: %d takes, %ld explain frames, foot slide %.3f cm, %ld joint-limit violations, "
        "contact max %.3f cm, %d far targets with a step (%d without)\n",
        toml.c_str(), r["takes"].get<int>(), r["explain_frames"].get<long>(), r["foot_slide_max_cm"].get<double>(),
        r["joint_limit_violations"].get<long>(), r["fingertip_board_contact_max_cm"].get<double>(),
        r["far_target_steps"].get<int>(), r["far_targets_without_step"].get<int>());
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
    auto value = [&](double& out) { return i + 1 < argc && parse_number(argv[++i], out); };
    double v = 0;
    if (a == "--out" && i + 1 < argc) session.out_dir = argv[++i];
    else if (a == "--check" && i + 1 < argc) check = argv[++i];
    else if (a == "--sheet" && i + 1 < argc) sheet = argv[++i];
    else if (a == "--captures-root" && i + 1 < argc) captures_root = argv[++i];
    else if (a == "--json") json = true;
    else if (a == "--seed" && value(v)) session.seed = static_cast<std::uint64_t>(v);
    else if (a == "--takes" && value(v)) session.takes = static_cast<int>(v);
    else if (a == "--fps" && value(v)) session.fps = v;
    else if (a == "--threads" && value(v)) session.threads = static_cast<int>(v);
    else if (a == "--sheet-columns" && value(v)) sheet_options.columns = std::max(1, static_cast<int>(v));
    else if (a == "--sheet-rows" && value(v)) sheet_options.max_rows = std::max(1, static_cast<int>(v));
    else return usage();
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
