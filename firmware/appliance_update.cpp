#include "firmware/appliance_update.hpp"

#include <chrono>
#include <cstdio>

#include "firmware/update/slot_state.hpp"
#include "firmware/update/update_status.hpp"
#include "update/keys.hpp"

namespace kiosk::firmware {

const char* firmware_version() { return KIOSK_FIRMWARE_VERSION; }

Result<std::unique_ptr<ApplianceUpdates>> ApplianceUpdates::open(const ApplianceUpdateOptions& o,
                                                                 const std::filesystem::path& factory_content) {
  update::UpdateConfig config;
  config.data_dir = o.data_dir;
  config.factory_content = factory_content;
  config.allow_rollback_bundles = o.allow_rollback_bundles;
  auto fw = update::parse_firmware_version(firmware_version());
  if (!fw) return fw.error();
  config.firmware_version = *fw;
  std::vector<std::string> key_paths;
  for (const auto& k : o.keys) key_paths.push_back(k.string());
  auto keys = update::read_public_keys(key_paths);
  if (!keys) return keys.error();
  config.trusted_keys = *keys;
  update::AgentOptions agent;
  agent.inbox = o.inbox;
  agent.usb = o.usb;
  if (!o.channel_url.empty()) {
    update::PullOptions pull;
    pull.url = o.channel_url;
    pull.work_dir = o.data_dir / "download";
    pull.pinned_ca_file = o.pinned_ca;
    agent.http = pull;
  }
  if ((!o.inbox.empty() || o.usb || !o.channel_url.empty()) && config.trusted_keys.empty())
    return make_error("content updates: --update-key PUBLIC is needed to accept bundles");
  return std::unique_ptr<ApplianceUpdates>(new ApplianceUpdates(std::move(config), std::move(agent)));
}

ApplianceUpdates::ApplianceUpdates(update::UpdateConfig config, update::AgentOptions agent)
    : config_(std::move(config)), agent_(config_, std::move(agent)) {}

ApplianceUpdates::~ApplianceUpdates() {
  stop_.store(true);
  if (thread_.joinable()) thread_.join();
  mark_booted_content_good();  // a short run (tests, --duration) still records a passed check
}

Result<Content> ApplianceUpdates::load_boot_content() {
  auto choice = update::start_content_run(config_);
  if (!choice) return choice.error();
  if (!choice->note.empty()) std::fprintf(stderr, "guide-appliance: content: %s\n", choice->note.c_str());
  auto content = load_content(choice->dir);
  while (!content && choice->slot != update::Slot::factory) {
    std::fprintf(stderr, "guide-appliance: content v%llu in slot %s failed to load: %s\n",
                 static_cast<unsigned long long>(choice->version), update::slot_name(choice->slot),
                 content.error().message.c_str());
    choice = update::roll_back(config_, "failed to load: " + content.error().message);
    if (!choice) return choice.error();
    content = load_content(choice->dir);
  }
  if (!content) return content.error();
  booted_ = *choice;
  return content;
}

void ApplianceUpdates::start_agent() {
  if (Status s = agent_.start(); !s) std::fprintf(stderr, "guide-appliance: updates: %s\n", s.error().message.c_str());
  thread_ = std::thread([this] { run_agent(); });
}

// The health check passed: blobs valid and every route planned (load_content), frames drawn.
// Only for the content that booted: an install since then switched the state to newer content.
void ApplianceUpdates::mark_booted_content_good() {
  if (marked_ || !frames_ok_.load(std::memory_order_acquire) || !booted_.trial) return;
  marked_ = true;
  auto state = update::read_state(config_.state_path());
  if (!state || state->active != booted_.slot || state->active_version != booted_.version) return;
  if (Status s = update::mark_good(config_); !s)
    std::fprintf(stderr, "guide-appliance: updates: %s\n", s.error().message.c_str());
}

void ApplianceUpdates::run_agent() {
  using namespace std::chrono;
  const auto t0 = steady_clock::now();
  while (!stop_.load()) {
    mark_booted_content_good();  // before any install: installs wait for it
    const auto now = static_cast<std::uint64_t>(duration_cast<milliseconds>(steady_clock::now() - t0).count());
    for (const update::AgentEvent& e : agent_.poll(now))
      std::fprintf(stderr, "guide-appliance: update from %s: %s\n", e.source.c_str(), e.message.c_str());
    std::this_thread::sleep_for(milliseconds(100));
  }
}

std::string ApplianceUpdates::status_line() const {
  auto state = update::read_state(config_.state_path());
  return state ? update::status_line(*state) : state.error().message;
}

Result<std::string> update_status_text(const std::filesystem::path& data_dir) {
  update::UpdateConfig config;
  config.data_dir = data_dir;
  auto state = update::read_state(config.state_path());
  if (!state) return state.error();
  return update::status_text(*state);
}

}  // namespace kiosk::firmware
