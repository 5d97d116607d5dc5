// kiosk-update: the update agent and the slot bookkeeping from a shell (tests, service scripts).
//
//   kiosk-update install BUNDLE  COMMON [--allow-rollback]
//   kiosk-update watch COMMON [--inbox DIR] [--usb [--mountinfo FILE]] [--url URL [--ca PEM]]
//                [--http-interval-ms N] [--backoff-initial-ms N] [--backoff-max-ms N]
//                [--exit-after-install] [--seconds S]        (--timeout-s: its older spelling)
//   kiosk-update start-run --data DIR [--factory DIR]     prints the content folder to run
//   kiosk-update mark-good --data DIR
//   kiosk-update roll-back --data DIR [--factory DIR] --reason TEXT
//   kiosk-update status --data DIR [--json [FILE]] [--verify]
// COMMON: --data DIR --key PUBLIC (repeatable) --firmware-version V [--factory DIR]
// Exit 0 on success, 1 on a refusal or failure (one line "kiosk-update: what"), 2 on usage.
#include <chrono>
#include <cstdio>
#include <cstring>
#include <limits>
#include <map>
#include <string>
#include <thread>
#include <type_traits>
#include <vector>

#include "core/number_text.hpp"
#include "firmware/update/content_run.hpp"
#include "firmware/update/installer.hpp"
#include "firmware/update/slot_manifest.hpp"
#include "cli/cli.hpp"
#include "cli/output.hpp"
#include "update/keys.hpp"
#include "firmware/update/update_agent.hpp"
#include "firmware/update/update_status.hpp"

namespace {

using namespace kiosk::update;

struct Args {
  std::string data, firmware_version, factory, inbox, mountinfo, url, ca, reason, bundle;
  std::vector<std::string> keys;
  std::optional<std::string> json;  // status --json [FILE]: "" is stdout
  bool allow_rollback = false, usb = false, exit_after_install = false, verify = false;
  std::uint32_t http_interval_ms = 0, backoff_initial_ms = 0, backoff_max_ms = 0;
  double timeout_s = 0;
};

void declare_data(kiosk::cli::Parser& c, Args& a) {
  c.option("--data", a.data, "DIR", "the A/B content slots and their state").required();
  c.option("--factory", a.factory, "DIR", "the factory content (the last fallback)");
}

void declare_common(kiosk::cli::Parser& c, Args& a) {
  declare_data(c, a);
  c.repeated("--key", a.keys, "PUBLIC", "a trusted bundle key").required();
  c.option("--firmware-version", a.firmware_version, "V", "the running firmware's version").required();
  c.flag("--allow-rollback", a.allow_rollback, "accept rollback bundles");
}

void declare(kiosk::cli::Parser& cli, Args& a) {
  kiosk::cli::Parser& install = cli.command("install", "verify and install a bundle into the inactive slot");
  install.positional("BUNDLE", a.bundle, "the bundle");
  declare_common(install, a);
  kiosk::cli::Parser& watch = cli.command("watch", "the update agent: inbox, USB and the fleet channel");
  declare_common(watch, a);
  watch.option("--inbox", a.inbox, "DIR", "a folder watched for bundles");
  watch.flag("--usb", a.usb, "bundles at the root of newly mounted filesystems");
  watch.option("--mountinfo", a.mountinfo, "FILE", "--usb: the mount table to watch (default /proc/self/mountinfo)");
  watch.option("--url", a.url, "URL", "the fleet channel");
  watch.option("--ca", a.ca, "PEM", "the channel's pinned CA");
  watch.option("--http-interval-ms", a.http_interval_ms, "N", "how often the channel is asked", std::uint32_t{0});
  watch.option("--backoff-initial-ms", a.backoff_initial_ms, "N", "first retry delay", std::uint32_t{0});
  watch.option("--backoff-max-ms", a.backoff_max_ms, "N", "longest retry delay", std::uint32_t{0});
  watch.flag("--exit-after-install", a.exit_after_install, "exit 0 after the first install");
  watch.option("--seconds", a.timeout_s, "S", "stop after S seconds (default: never)", 0.0);
  watch.alias("--timeout-s", "--seconds");
  kiosk::cli::Parser& start = cli.command("start-run", "prints the content folder to run (counts a boot try)");
  declare_data(start, a);
  kiosk::cli::Parser& good = cli.command("mark-good", "the running slot passed its health check");
  declare_data(good, a);
  kiosk::cli::Parser& back = cli.command("roll-back", "back to the other slot (or the factory content)");
  declare_data(back, a);
  back.option("--reason", a.reason, "TEXT", "why, for the state's record");
  kiosk::cli::Parser& status = cli.command("status", "which slot and version run, the last attempt");
  declare_data(status, a);
  status.optional_value("--json", a.json, "FILE", "as JSON, to FILE or stdout");
  status.flag("--verify", a.verify, "also check the active slot's blobs");
}

kiosk::Result<UpdateConfig> config_from(const Args& a, bool needs_keys) {
  UpdateConfig c;
  c.data_dir = a.data;
  c.factory_content = a.factory;
  c.allow_rollback_bundles = a.allow_rollback;
  if (!needs_keys) return c;
  auto keys = read_public_keys(a.keys);
  if (!keys) return keys.error();
  c.trusted_keys = *keys;
  auto fw = parse_firmware_version(a.firmware_version);
  if (!fw) return kiosk::make_error("--firmware-version: " + fw.error().message);
  c.firmware_version = *fw;
  return c;
}

int watch(const UpdateConfig& c, const Args& a, const kiosk::cli::Parser& cli) {
  AgentOptions o;
  o.inbox = a.inbox;
  o.usb = a.usb;
  if (!a.mountinfo.empty()) o.mountinfo = a.mountinfo;
  o.local_interval_ms = 100;
  if (!a.url.empty()) {
    PullOptions p;
    p.url = a.url;
    p.work_dir = c.data_dir / "download";
    p.pinned_ca_file = a.ca;
    if (cli.given("--backoff-initial-ms")) p.backoff_initial_ms = a.backoff_initial_ms;
    if (cli.given("--backoff-max-ms")) p.backoff_max_ms = a.backoff_max_ms;
    p.stall_timeout_s = 5;
    o.http = p;
    if (cli.given("--http-interval-ms")) o.http_interval_ms = a.http_interval_ms;
  }
  const double timeout_s = a.timeout_s;
  UpdateAgent agent(c, o);
  if (kiosk::Status s = agent.start(); !s) return cli.fail(s.error().message);
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  const auto elapsed_ms = [&] {
    return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::milliseconds>(clock::now() - t0).count());
  };
  while (timeout_s <= 0 || elapsed_ms() < timeout_s * 1000) {
    for (const AgentEvent& e : agent.poll(elapsed_ms())) {
      std::printf("%s: %s\n", e.source.c_str(), e.message.c_str());
      std::fflush(stdout);
      if (e.installed && a.exit_after_install) return 0;
    }
    std::this_thread::sleep_for(
        std::chrono::milliseconds(std::min<std::uint64_t>(agent.next_poll_ms(elapsed_ms()), 100)));
  }
  char seconds[32];
  std::snprintf(seconds, sizeof seconds, "%g", timeout_s);
  return a.exit_after_install ? cli.fail(std::string("nothing installed within ") + seconds + " s") : 0;
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  kiosk::cli::Parser cli("kiosk-update", "the update agent and the slot bookkeeping from a shell");
  declare(cli, a);
  if (auto exit = cli.parse(argc, argv)) return *exit;
  const std::string& command = cli.command();
  const auto fail = [&cli](const std::string& why) { return cli.fail(why); };
  const bool needs_keys = command == "install" || command == "watch";
  auto config = config_from(a, needs_keys);
  if (!config) return fail(config.error().message);
  const UpdateConfig& c = *config;
  if (command == "install") {
    auto done = install_bundle(c, a.bundle, "file:" + a.bundle);
    if (!done) return fail(done.error().message);
    std::printf("installed v%llu into slot %s\n", static_cast<unsigned long long>(done->version),
                slot_name(done->slot));
    return 0;
  }
  if (command == "watch") return watch(c, a, cli);
  if (command == "start-run") {
    auto choice = start_content_run(c);
    if (!choice) return fail(choice.error().message);
    std::printf("%s\n", choice->dir.string().c_str());
    if (!choice->note.empty()) std::fprintf(stderr, "kiosk-update: %s\n", choice->note.c_str());
    return 0;
  }
  if (command == "mark-good") {
    if (kiosk::Status s = mark_good(c); !s) return fail(s.error().message);
    return 0;
  }
  if (command == "roll-back") {
    auto choice = roll_back(c, a.reason.empty() ? "rolled back by hand" : a.reason);
    if (!choice) return fail(choice.error().message);
    std::printf("%s\n", choice->dir.string().c_str());
    return 0;
  }
  if (command == "status") {
    auto state = read_state(c.state_path());
    if (!state) return fail(state.error().message);
    if (a.verify && state->active != Slot::factory) {
      auto slot = verify_slot(c.slot_dir(state->active));
      if (!slot) return fail("active slot damaged: " + slot.error().message);
      if (slot->content_version != state->active_version) return fail("active slot holds another version");
    }
    if (!a.json) return std::fputs(status_text(*state).c_str(), stdout), 0;
    if (kiosk::Status s = kiosk::cli::write_output(*a.json, status_json(*state)); !s) return fail(s.error().message);
    return 0;
  }
  return fail("unknown command " + command);
}
