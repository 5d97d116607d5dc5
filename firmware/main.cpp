// guide-appliance: the kiosk program. Boots straight into the guide and runs visits.
//
//   guide-appliance --board board/sim/board.toml [--content DIR] [--scenario S]
//                   [--frames-out DIR] [--frame-every N] [--report R.json] [--duration SECONDS] [--fast]
//                   [--update-data DIR [--update-key PUB]... [--update-inbox DIR] [--update-usb]
//                    [--update-url URL [--update-ca PEM] [--update-interval S]] [--update-allow-rollback]]
//   guide-appliance --update-status (--update-data DIR | --board BOARD.toml)   which slot and version run,
//                                                                               the last attempt
// The --update-* flags override board.toml's [update] table.
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/file_io.hpp"
#include "core/number_text.hpp"
#include "firmware/appliance.hpp"
#include "firmware/report/report_json.hpp"
#include "firmware/service/check_config.hpp"
#include "firmware/service/self_test.hpp"
#include "firmware/service/version_text.hpp"
#include "hal/clock/monotonic_clock.hpp"
#include "hal/display_kms/kms_display.hpp"

namespace {

// As early as a program can note the time: the origin of first_frame_ms.
const std::int64_t g_process_start_ns = kiosk::hal::MonotonicClock().now_ns();

void usage() {
  std::fprintf(stderr,
               "usage: guide-appliance --board BOARD.toml [--content DIR] [--scenario SCENARIO.toml]\n"
               "                       [--frames-out DIR] [--frame-every N] [--report REPORT.json]\n"
               "                       [--duration SECONDS] [--fast]\n"
               "                       [--update-data DIR [--update-key PUB]... [--update-inbox DIR] [--update-usb]\n"
               "                        [--update-url URL [--update-ca PEM] [--update-interval S]]\n"
               "                        [--update-allow-rollback]]   (over board.toml's [update])\n"
               "       guide-appliance --update-status (--update-data DIR | --board BOARD.toml)\n"
               "       guide-appliance --list-outputs   (the DRM cards, connectors and modes the box sees)\n"
               "       guide-appliance --check-config BOARD.toml [--content DIR]   (board and content checked, no "
               "device opened)\n"
               "       guide-appliance --version [--content DIR]\n"
               "       guide-appliance --self-test [--board BOARD.toml] [--content DIR] [--report REPORT.json]\n"
               "                       (pattern, tone, microphone level, depth: a report per part)\n"
               "Defaults: --board <program>/../etc/guide-kiosk/board.toml or /etc/guide-kiosk/board.toml,\n          "
               "--content <program>/../share/guide-kiosk/content or /usr/share/guide-kiosk/content\n");
}

bool g_update_status = false;
bool g_check_config = false;
bool g_version = false;
bool g_self_test = false;

bool strict(const kiosk::Status& s) {
  if (!s) std::fprintf(stderr, "guide-appliance: %s\n", s.error().message.c_str());
  return s.ok();
}

bool parse(int argc, char** argv, kiosk::firmware::ApplianceOptions& o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](const char* name) -> const char* {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "guide-appliance: %s needs a value\n", name);
        return nullptr;
      }
      return argv[++i];
    };
    const char* v = nullptr;
    if (a == "--fast") o.fast = true;
    else if (a == "--update-status") g_update_status = true;
    else if (a == "--version") g_version = true;
    else if (a == "--self-test") g_self_test = true;
    else if (a == "--check-config" && (v = value("--check-config"))) g_check_config = true, o.board = v;
    else if (a == "--update-usb") o.update.usb = true;
    else if (a == "--update-allow-rollback") o.update.allow_rollback_bundles = true;
    else if (a == "--update-data" && (v = value("--update-data"))) o.update.data_dir = v;
    else if (a == "--update-key" && (v = value("--update-key"))) o.update.keys.emplace_back(v);
    else if (a == "--update-inbox" && (v = value("--update-inbox"))) o.update.inbox = v;
    else if (a == "--update-url" && (v = value("--update-url"))) o.update.channel_url = v;
    else if (a == "--update-ca" && (v = value("--update-ca"))) o.update.pinned_ca = v;
    else if (a == "--update-interval" && (v = value("--update-interval"))) {
      char* end = nullptr;
      const long s = std::strtol(v, &end, 10);
      if (*end || s < 1 || s > 7 * 24 * 3600) {
        std::fprintf(stderr,
                     "guide-appliance: --update-interval: \"%s\" is not a whole number of seconds in [1, 604800]\n", v);
        return false;
      }
      o.update.http_interval_s = static_cast<std::uint32_t>(s);
    } else if (a == "--board" && (v = value("--board"))) o.board = v;
    else if (a == "--content" && (v = value("--content"))) o.content = v;
    else if (a == "--scenario" && (v = value("--scenario"))) o.scenario = v;
    else if (a == "--frames-out" && (v = value("--frames-out"))) o.frames_out = v;
    else if (a == "--report" && (v = value("--report"))) o.report = v;
    else if (a == "--frame-every" && (v = value("--frame-every"))) {
      if (!strict(kiosk::parse_into(a, v, o.frame_every, 1, 1000000))) return false;
    } else if (a == "--duration" && (v = value("--duration"))) {
      double seconds = 0;
      if (!strict(kiosk::parse_into(a, v, seconds, 0.0, 1e9))) return false;
      if (!(seconds > 0)) return strict(kiosk::make_error(a + ": '" + v + "' is not a positive number of seconds"));
      o.duration_s = seconds;
    } else {
      if (a == "--help" || a == "-h") return usage(), false;
      if (!v) std::fprintf(stderr, "guide-appliance: unknown or incomplete option \"%s\"\n", a.c_str());
      usage();
      return false;
    }
  }
  return true;
}

void on_signal(int) { kiosk::firmware::request_stop(); }

}  // namespace

int main(int argc, char** argv) {
  if (argc == 2 && std::string(argv[1]) == "--list-outputs") {
    auto outputs = kiosk::hal::list_kms_outputs();
    if (!outputs) {
      std::fprintf(stderr, "guide-appliance: %s\n", outputs.error().message.c_str());
      return 1;
    }
    std::fputs(outputs->c_str(), stdout);
    return 0;
  }
  kiosk::firmware::ApplianceOptions options;
  if (!parse(argc, argv, options)) return 2;
  if (g_version) return std::fputs(kiosk::firmware::version_text(options.content).c_str(), stdout), 0;
  if (g_check_config) return kiosk::firmware::run_check_config(options.board, options.content);
  if (g_self_test) return kiosk::firmware::run_self_test(options);
  if (g_update_status) {
    std::filesystem::path data_dir = options.update.data_dir;
    if (data_dir.empty()) {  // board.toml's [update] data_dir
      auto board = kiosk::firmware::load_board_config(options.board);
      if (!board) {
        std::fprintf(stderr, "guide-appliance: %s\n", board.error().message.c_str());
        return 1;
      }
      data_dir = board->update.data_dir;
    }
    if (data_dir.empty()) return usage(), 2;
    auto text = kiosk::firmware::update_status_text(data_dir);
    if (!text) {
      std::fprintf(stderr, "guide-appliance: %s\n", text.error().message.c_str());
      return 1;
    }
    std::fputs(text->c_str(), stdout);
    return 0;
  }
  // The report's path is checked before the run, not after it.
  if (!options.report.empty())
    if (auto s = kiosk::check_output_path(options.report); !s) {
      std::fprintf(stderr, "guide-appliance: %s\n", s.error().message.c_str());
      return 1;
    }
  // SIGTERM and SIGINT keep their default action while booting (loading and checking content,
  // building the planner's tables): a stop then ends the process at once, with nothing written.
  // Once booted they ask the loop to stop, so the run ends cleanly and the report is written.
  auto appliance = kiosk::firmware::Appliance::boot(options, g_process_start_ns);
  if (!appliance) {
    std::fprintf(stderr, "guide-appliance: %s\n", appliance.error().message.c_str());
    return 1;
  }
  std::signal(SIGTERM, on_signal);
  std::signal(SIGINT, on_signal);
  auto report = (*appliance)->run();
  if (!report) {
    std::fprintf(stderr, "guide-appliance: %s\n", report.error().message.c_str());
    return 1;
  }
  if (!options.report.empty())
    if (auto s = kiosk::firmware::write_report_json(*report, options.report, (*appliance)->content()); !s) {
      std::fprintf(stderr, "guide-appliance: %s\n", s.error().message.c_str());
      return 1;
    }
  std::fprintf(
      stderr,
      "guide-appliance: %llu ticks, first frame %.1f ms, %llu overruns, %llu heap allocations in ticks, %zu visits\n",
      static_cast<unsigned long long>(report->ticks), report->first_frame_ms,
      static_cast<unsigned long long>(report->overruns),
      static_cast<unsigned long long>(report->heap_allocations_in_ticks), report->visits.size());
  return 0;
}
