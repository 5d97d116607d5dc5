// guide-appliance: the kiosk program. Boots straight into the guide and runs visits.
//
//   guide-appliance [--board BOARD.toml] [--content DIR] [--scenario S] [--calibrate]
//                   [--frames-out DIR] [--frame-every N] [--json [FILE]] [--seconds S] [--fast]
//                   [--update-data DIR [--update-key PUB]... [--update-inbox DIR] [--update-usb]
//                    [--update-url URL [--update-ca PEM] [--update-interval S]] [--update-allow-rollback]]
//   guide-appliance --update-status (--update-data DIR | --board BOARD.toml)   which slot and version run,
//                                                                               the last attempt
//   guide-appliance --list-outputs   the DRM cards, connectors and modes the box sees
//   guide-appliance --check-config BOARD.toml [--content DIR]   board and content checked, no device opened
//   guide-appliance --self-test [--board BOARD.toml] [--json FILE]   projector, speaker, microphone, depth, buttons
//   guide-appliance --version [--content DIR]   program, formats, the content's versions and build ids
// Without --board/--content: beside the program (../etc/guide-kiosk, ../share/guide-kiosk/content),
// else the system paths (firmware/service/system_paths.hpp). The --update-* flags override board.toml's [update] table.
// --report and --duration are the older spellings of --json and --seconds.
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

#include "cli/cli.hpp"
#include "cli/output.hpp"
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

// The modes besides the run itself, each a flag that answers and exits.
struct Modes {
  bool update_status = false;
  bool list_outputs = false;
  bool version = false;
  bool self_test = false;
  std::string check_config;  // the board to check
};

kiosk::cli::Take path_into(std::filesystem::path& out) {
  return [&out](const std::string& v) { return out = v, kiosk::Status{}; };
}

void declare(kiosk::cli::Parser& cli, kiosk::firmware::ApplianceOptions& o, std::optional<std::string>& json,
             Modes& modes) {
  cli.option("--board", "BOARD.toml",
             "the board: backends, geometry, calibration (default <program>/../etc/guide-kiosk/board.toml, else "
             "/etc/guide-kiosk/board.toml)",
             path_into(o.board));
  cli.option("--content", "DIR",
             "the content: map.blob, motion.blob, poster (default <program>/../share/guide-kiosk/content, else "
             "/usr/share/guide-kiosk/content)",
             path_into(o.content));
  cli.option("--scenario", "SCENARIO.toml", "the sim board's script of visitors", path_into(o.scenario));
  cli.option("--frames-out", "DIR", "write the frames as PNG (and voice.wav) here", path_into(o.frames_out));
  cli.option("--frame-every", o.frame_every, "N", "write every N-th frame", 1, 1000000);
  cli.optional_value("--json", json, "FILE", "the run report as JSON, to FILE or stdout, after the run");
  cli.alias("--report", "--json");
  cli.option("--seconds", "S", "run for S seconds (default: the scenario's, or forever)",
             [&o](const std::string& v) -> kiosk::Status {
               double seconds = 0;
               if (kiosk::Status s = kiosk::parse_into("--seconds", v, seconds, 0.0, 1e9); !s) return s;
               if (!(seconds > 0))
                 return kiosk::make_error("--seconds: '" + v + "' is not a positive number of seconds");
               o.duration_s = seconds;
               return {};
             });
  cli.alias("--duration", "--seconds");
  cli.flag("--fast", o.fast, "simulated clock, ticks back to back (sim boards)");
  cli.flag("--calibrate", o.calibrate,
           "calibrate the projector with the buttons first (as holding board.toml's [calibration] enter_buttons "
           "at boot), then run");
  cli.option("--update-data", "DIR", "the A/B content slots and their state (turns updates on)",
             path_into(o.update.data_dir));
  cli.repeated("--update-key", "PUB", "a trusted bundle key (replaces the board's list)",
               [&o](const std::string& v) { return o.update.keys.emplace_back(v), kiosk::Status{}; });
  cli.option("--update-inbox", "DIR", "a folder watched for bundles", path_into(o.update.inbox));
  cli.flag("--update-usb", o.update.usb, "bundles at the root of newly mounted filesystems");
  cli.option("--update-url", o.update.channel_url, "URL", "the fleet channel");
  cli.option("--update-ca", o.update.pinned_ca, "PEM", "the channel's pinned CA");
  cli.option("--update-interval", o.update.http_interval_s, "S", "how often the channel is asked", std::uint32_t{1},
             std::uint32_t{7 * 24 * 3600});
  cli.flag("--update-allow-rollback", o.update.allow_rollback_bundles, "accept rollback bundles");
  cli.flag("--update-status", modes.update_status,
           "print which slot and version run and the last attempt (--update-data or --board), and exit");
  cli.flag("--list-outputs", modes.list_outputs, "print the DRM cards, connectors and modes the box sees, and exit");
  cli.option("--check-config", modes.check_config, "BOARD.toml",
             "check the board and its content (--content) without opening a device, and exit");
  cli.flag("--self-test", modes.self_test,
           "test the board's projector, speaker, microphone, depth sensor and buttons, report each (--json), exit");
  // Its own --version: also the content's blob versions and build ids (--content).
  cli.flag("--version", modes.version, "print the versions of the program, the formats and the content, and exit");
}

int list_outputs(const kiosk::cli::Parser& cli) {
  auto outputs = kiosk::hal::list_kms_outputs();
  if (!outputs) return cli.fail(outputs.error().message);
  std::fputs(outputs->c_str(), stdout);
  return 0;
}

int update_status(const kiosk::cli::Parser& cli, const kiosk::firmware::ApplianceOptions& options) {
  std::filesystem::path data_dir = options.update.data_dir;
  if (data_dir.empty()) {  // board.toml's [update] data_dir
    auto board = kiosk::firmware::load_board_config(options.board);
    if (!board) return cli.fail(board.error().message);
    data_dir = board->update.data_dir;
  }
  if (data_dir.empty())
    return cli.usage_error("--update-status needs --update-data DIR or a board with [update] data_dir");
  auto text = kiosk::firmware::update_status_text(data_dir);
  if (!text) return cli.fail(text.error().message);
  std::fputs(text->c_str(), stdout);
  return 0;
}

void on_signal(int) { kiosk::firmware::request_stop(); }

}  // namespace

int main(int argc, char** argv) {
  kiosk::firmware::ApplianceOptions options;
  std::optional<std::string> json;  // --json [FILE]: "" is stdout
  Modes modes;
  kiosk::cli::Parser cli("guide-appliance", "the kiosk program: boots straight into the guide and runs visits");
  declare(cli, options, json, modes);
  if (auto exit = cli.parse(argc, argv)) return *exit;
  if (modes.list_outputs) return list_outputs(cli);
  if (modes.update_status) return update_status(cli, options);
  if (modes.version) return std::fputs(kiosk::firmware::version_text(options.content).c_str(), stdout), 0;
  if (!modes.check_config.empty()) return kiosk::firmware::run_check_config(modes.check_config, options.content);
  // The report's path is checked before the run, not after it.
  if (json) {
    if (auto s = kiosk::cli::check_output(*json); !s) return cli.fail(s.error().message);
    if (!kiosk::cli::is_stdout(*json)) options.report = *json;
  }
  if (modes.self_test) return kiosk::firmware::run_self_test(options);
  // SIGTERM and SIGINT keep their default action while booting (loading and checking content,
  // building the planner's tables): a stop then ends the process at once, with nothing written.
  // Once booted they ask the loop to stop, so the run ends cleanly and the report is written.
  auto appliance = kiosk::firmware::Appliance::boot(options, g_process_start_ns);
  if (!appliance) return cli.fail(appliance.error().message);
  std::signal(SIGTERM, on_signal);
  std::signal(SIGINT, on_signal);
  auto report = (*appliance)->run();
  if (!report) return cli.fail(report.error().message);
  if (!options.report.empty()) {
    if (auto s = kiosk::firmware::write_report_json(*report, options.report, (*appliance)->content()); !s)
      return cli.fail(s.error().message);
  } else if (json) {
    if (auto s = kiosk::cli::write_output("", kiosk::firmware::report_json_text(*report, (*appliance)->content())); !s)
      return cli.fail(s.error().message);
  }
  std::fprintf(
      stderr,
      "guide-appliance: %llu ticks, first frame %.1f ms, %llu overruns, %llu heap allocations in ticks, %zu visits\n",
      static_cast<unsigned long long>(report->ticks), report->first_frame_ms,
      static_cast<unsigned long long>(report->overruns),
      static_cast<unsigned long long>(report->heap_allocations_in_ticks), report->visits.size());
  return 0;
}
