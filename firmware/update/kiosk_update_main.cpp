// kiosk-update: the update agent and the slot bookkeeping from a shell (tests, service scripts).
//
//   kiosk-update install BUNDLE  COMMON [--allow-rollback]
//   kiosk-update watch COMMON [--inbox DIR] [--usb [--mountinfo FILE]] [--url URL [--ca PEM]]
//                [--http-interval-ms N] [--backoff-initial-ms N] [--backoff-max-ms N]
//                [--exit-after-install] [--timeout-s S]
//   kiosk-update start-run --data DIR [--factory DIR]     prints the content folder to run
//   kiosk-update mark-good --data DIR
//   kiosk-update roll-back --data DIR [--factory DIR] --reason TEXT
//   kiosk-update status --data DIR [--json] [--verify]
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
#include "update/keys.hpp"
#include "firmware/update/update_agent.hpp"
#include "firmware/update/update_status.hpp"

namespace {

using namespace kiosk::update;

struct Args {
  std::string command, positional;
  std::map<std::string, std::vector<std::string>> values;
  std::map<std::string, bool> flags;
  std::string one(const std::string& k) const { return values.count(k) ? values.at(k).back() : std::string{}; }
  bool flag(const std::string& k) const { return flags.count(k) > 0; }
};

const char* kValueOptions[] = {"--data",
                               "--key",
                               "--firmware-version",
                               "--factory",
                               "--inbox",
                               "--mountinfo",
                               "--url",
                               "--ca",
                               "--http-interval-ms",
                               "--backoff-initial-ms",
                               "--backoff-max-ms",
                               "--timeout-s",
                               "--reason"};
const char* kFlagOptions[] = {"--allow-rollback", "--usb", "--exit-after-install", "--json", "--verify"};

int usage(const std::string& why) {
  if (!why.empty()) std::fprintf(stderr, "kiosk-update: %s\n", why.c_str());
  std::fprintf(stderr,
               "usage: kiosk-update install BUNDLE --data DIR --key PUB... --firmware-version V [--factory DIR] "
               "[--allow-rollback]\n"
               "       kiosk-update watch --data DIR --key PUB... --firmware-version V [--inbox DIR] [--usb] [--url "
               "URL [--ca PEM]]\n"
               "       kiosk-update start-run|mark-good|status|roll-back --data DIR [--factory DIR] [--json] "
               "[--verify] [--reason T]\n");
  return 2;
}

int fail(const std::string& what) {
  std::fprintf(stderr, "kiosk-update: %s\n", what.c_str());
  return 1;
}

bool parse_args(int argc, char** argv, Args& a, std::string& why) {
  if (argc < 2) return (why = "no command"), false;
  a.command = argv[1];
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    bool known = false;
    for (const char* o : kValueOptions)
      if (arg == o) {
        if (i + 1 >= argc) return (why = arg + " needs a value"), false;
        a.values[arg].push_back(argv[++i]);
        known = true;
      }
    for (const char* o : kFlagOptions)
      if (arg == o) a.flags[arg] = known = true;
    if (known) continue;
    if (arg.rfind("--", 0) == 0 || !a.positional.empty()) return (why = "unknown argument " + arg), false;
    a.positional = arg;
  }
  if (a.one("--data").empty()) return (why = "--data DIR is required"), false;
  return true;
}

kiosk::Result<UpdateConfig> config_from(const Args& a, bool needs_keys) {
  UpdateConfig c;
  c.data_dir = a.one("--data");
  c.factory_content = a.one("--factory");
  c.allow_rollback_bundles = a.flag("--allow-rollback");
  if (!needs_keys) return c;
  if (!a.values.count("--key")) return kiosk::make_error("--key PUBLIC is required");
  auto keys = read_public_keys(a.values.at("--key"));
  if (!keys) return keys.error();
  c.trusted_keys = *keys;
  auto fw = parse_firmware_version(a.one("--firmware-version"));
  if (!fw) return kiosk::make_error("--firmware-version: " + fw.error().message);
  c.firmware_version = *fw;
  return c;
}

// An optional whole number of milliseconds (or seconds) from the command line: strict (no
// "abc" as 0, no "-1" as 2^64-1); `ok` turns false with the error printed.
template <class T>
void optional_number(const Args& a, const char* flag, T& out, bool& ok) {
  if (a.one(flag).empty() || !ok) return;
  if constexpr (std::is_floating_point_v<T>) {
    auto v = kiosk::parse_real(flag, a.one(flag), 0.0);
    if (v) out = *v;
    else ok = (fail(v.error().message), false);
  } else {
    auto v = kiosk::parse_unsigned(flag, a.one(flag), std::numeric_limits<T>::max());
    if (v) out = static_cast<T>(*v);
    else ok = (fail(v.error().message), false);
  }
}

int watch(const UpdateConfig& c, const Args& a) {
  AgentOptions o;
  bool ok = true;
  o.inbox = a.one("--inbox");
  o.usb = a.flag("--usb");
  if (!a.one("--mountinfo").empty()) o.mountinfo = a.one("--mountinfo");
  o.local_interval_ms = 100;
  if (!a.one("--url").empty()) {
    PullOptions p;
    p.url = a.one("--url");
    p.work_dir = c.data_dir / "download";
    p.pinned_ca_file = a.one("--ca");
    optional_number(a, "--backoff-initial-ms", p.backoff_initial_ms, ok);
    optional_number(a, "--backoff-max-ms", p.backoff_max_ms, ok);
    p.stall_timeout_s = 5;
    o.http = p;
    optional_number(a, "--http-interval-ms", o.http_interval_ms, ok);
  }
  double timeout_s = 0;
  optional_number(a, "--timeout-s", timeout_s, ok);
  if (!ok) return 2;
  UpdateAgent agent(c, o);
  if (kiosk::Status s = agent.start(); !s) return fail(s.error().message);
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  const auto elapsed_ms = [&] {
    return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::milliseconds>(clock::now() - t0).count());
  };
  while (timeout_s <= 0 || elapsed_ms() < timeout_s * 1000) {
    for (const AgentEvent& e : agent.poll(elapsed_ms())) {
      std::printf("%s: %s\n", e.source.c_str(), e.message.c_str());
      std::fflush(stdout);
      if (e.installed && a.flag("--exit-after-install")) return 0;
    }
    std::this_thread::sleep_for(
        std::chrono::milliseconds(std::min<std::uint64_t>(agent.next_poll_ms(elapsed_ms()), 100)));
  }
  return a.flag("--exit-after-install") ? fail("nothing installed within " + a.one("--timeout-s") + " s") : 0;
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  std::string why;
  if (argc >= 2 && (std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0)) return usage(""), 0;
  if (!parse_args(argc, argv, a, why)) return usage(why);
  const bool needs_keys = a.command == "install" || a.command == "watch";
  auto config = config_from(a, needs_keys);
  if (!config) return fail(config.error().message);
  const UpdateConfig& c = *config;
  if (a.command == "install") {
    if (a.positional.empty()) return usage("install needs a BUNDLE");
    auto done = install_bundle(c, a.positional, "file:" + a.positional);
    if (!done) return fail(done.error().message);
    std::printf("installed v%llu into slot %s\n", static_cast<unsigned long long>(done->version),
                slot_name(done->slot));
    return 0;
  }
  if (a.command == "watch") return watch(c, a);
  if (a.command == "start-run") {
    auto choice = start_content_run(c);
    if (!choice) return fail(choice.error().message);
    std::printf("%s\n", choice->dir.string().c_str());
    if (!choice->note.empty()) std::fprintf(stderr, "kiosk-update: %s\n", choice->note.c_str());
    return 0;
  }
  if (a.command == "mark-good") {
    if (kiosk::Status s = mark_good(c); !s) return fail(s.error().message);
    return 0;
  }
  if (a.command == "roll-back") {
    auto choice = roll_back(c, a.one("--reason").empty() ? "rolled back by hand" : a.one("--reason"));
    if (!choice) return fail(choice.error().message);
    std::printf("%s\n", choice->dir.string().c_str());
    return 0;
  }
  if (a.command == "status") {
    auto state = read_state(c.state_path());
    if (!state) return fail(state.error().message);
    if (a.flag("--verify") && state->active != Slot::factory) {
      auto slot = verify_slot(c.slot_dir(state->active));
      if (!slot) return fail("active slot damaged: " + slot.error().message);
      if (slot->content_version != state->active_version) return fail("active slot holds another version");
    }
    std::fputs((a.flag("--json") ? status_json(*state) : status_text(*state)).c_str(), stdout);
    return 0;
  }
  return usage("unknown command " + a.command);
}
