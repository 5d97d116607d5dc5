#include "firmware/appliance_update.hpp"

#include <chrono>
#include <cstdio>
#include <cstring>

#include "firmware/update/slot_state.hpp"
#include "firmware/update/update_status.hpp"
#include "update/keys.hpp"

namespace kiosk::firmware {

const char* firmware_version() { return KIOSK_FIRMWARE_VERSION; }

ApplianceUpdateOptions merged_update_options(const BoardUpdateConfig& board, const ApplianceUpdateOptions& flags) {
  ApplianceUpdateOptions o = flags;
  if (o.data_dir.empty()) o.data_dir = board.data_dir;
  if (o.keys.empty()) o.keys = board.keys;
  if (o.inbox.empty()) o.inbox = board.inbox;
  o.usb = flags.usb || board.usb;
  if (o.channel_url.empty()) o.channel_url = board.url;
  if (o.pinned_ca.empty()) o.pinned_ca = board.ca.string();
  if (o.http_interval_s == 0) o.http_interval_s = static_cast<std::uint32_t>(board.interval_s);
  o.allow_rollback_bundles = flags.allow_rollback_bundles || board.allow_rollback;
  return o;
}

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
  agent.http_interval_ms = o.http_interval_s * 1000;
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
    return make_error(
        "content updates: a trusted key (--update-key PUBLIC or board.toml [update] keys) is needed "
        "to accept bundles");
  return std::unique_ptr<ApplianceUpdates>(new ApplianceUpdates(std::move(config), std::move(agent)));
}

ApplianceUpdates::ApplianceUpdates(update::UpdateConfig config, update::AgentOptions agent)
    : config_(std::move(config)), agent_(config_, std::move(agent)) {}

ApplianceUpdates::~ApplianceUpdates() {
  stop_.store(true);
  if (thread_.joinable()) thread_.join();
  handle_swap_news();          // a health check that passed just before the end still counts
  swap_.reset();               // the loader: joined, what it holds freed
  mark_booted_content_good();  // a short run (tests, --duration) still records a passed check
}

void ApplianceUpdates::say(const std::string& line, bool failed) {
  std::lock_guard lock(mutex_);
  if (log_sink_) log_sink_(line, failed);
  else std::fprintf(stderr, "guide-appliance: %s\n", line.c_str());
  if (status_sink_) status_sink_(status_line());
}

void ApplianceUpdates::enable_hot_swap(Builder build, StatusSink status, LogLine log) {
  {
    std::lock_guard lock(mutex_);
    status_sink_ = std::move(status);
    log_sink_ = std::move(log);
  }
  swap_ = std::make_unique<update::ContentSwap<GuideBuild>>(
      config_,
      [build = std::move(build)](const update::ContentChoice& choice) -> Result<std::unique_ptr<GuideBuild>> {
        auto built = build(choice);
        if (built && *built) {
          (*built)->version = choice.version;
          (*built)->slot = update::slot_name(choice.slot);
        }
        return built;
      },
      [this](const std::string& line) { say(line); });
}

void ApplianceUpdates::deliver(const std::filesystem::path& bundle) {
  std::lock_guard lock(mutex_);
  deliveries_.push_back(bundle);
}

// The sim's courier: each delivered bundle appears in the inbox whole (hidden while copied).
void ApplianceUpdates::deliver_pending() {
  std::vector<std::filesystem::path> todo;
  {
    std::lock_guard lock(mutex_);
    todo.swap(deliveries_);
  }
  const std::filesystem::path& inbox = agent_.options().inbox;
  for (const auto& bundle : todo) {
    const auto part = inbox / ("." + bundle.filename().string() + ".part");
    std::error_code ec;
    std::filesystem::copy_file(bundle, part, std::filesystem::copy_options::overwrite_existing, ec);
    if (!ec) std::filesystem::rename(part, inbox / bundle.filename(), ec);
    say(ec ? "update: could not deliver " + bundle.string() + " to " + inbox.string() + ": " + ec.message()
           : "update: " + bundle.filename().string() + " arrived in the inbox",
        static_cast<bool>(ec));
  }
}

void ApplianceUpdates::swapped(const GuideBuild& build, std::uint64_t tick, double after_attract_s,
                               double ready_to_swap_s) {
  note_.tick = tick;
  note_.version = build.version;
  note_.slot = {};
  std::memcpy(note_.slot.data(), build.slot.data(), std::min(build.slot.size(), note_.slot.size() - 1));
  note_.after_attract_s = after_attract_s;
  note_.ready_to_swap_s = ready_to_swap_s;
  note_.build_s = build.build_s;
  health_.store(SwapHealth::pending, std::memory_order_relaxed);
  swap_seq_.fetch_add(1, std::memory_order_release);
}

namespace {

const char* health_reason(SwapHealth h) {
  switch (h) {
    case SwapHealth::route_unplanned:
      return "a destination has no planned route";
    case SwapHealth::pose_not_finite:
      return "the guide's pose was not finite";
    case SwapHealth::render_failed:
      return "frames did not render";
    default:
      return "";
  }
}

}  // namespace

// Agent thread: what the tick did with swapped content, logged and acted on.
void ApplianceUpdates::handle_swap_news() {
  const std::uint64_t seq = swap_seq_.load(std::memory_order_acquire);
  if (seq != swaps_seen_) {
    swaps_seen_ = seq;
    ContentSwapEntry e{
        note_.tick, note_.version, note_.slot.data(), note_.after_attract_s, note_.ready_to_swap_s, note_.build_s, ""};
    char line[256];
    std::snprintf(line, sizeof line,
                  "content swap: v%llu from slot %s runs from tick %llu, %.3f s after it could (attract with the "
                  "build there; built in %.2f s off the tick, arrived %.3f s before the swap)",
                  static_cast<unsigned long long>(e.version), e.slot.c_str(), static_cast<unsigned long long>(e.tick),
                  e.after_attract_s, e.build_s, e.ready_to_swap_s);
    {
      std::lock_guard lock(mutex_);
      swaps_.push_back(std::move(e));
    }
    say(line);
  }
  const SwapHealth h = health_.load(std::memory_order_acquire);
  if (h == SwapHealth::pending || !swap_) return;
  health_.store(SwapHealth::pending, std::memory_order_relaxed);
  {
    std::lock_guard lock(mutex_);
    if (!swaps_.empty()) swaps_.back().health = h == SwapHealth::healthy ? "passed" : health_reason(h);
  }
  if (h == SwapHealth::healthy) swap_->confirm_healthy();
  else swap_->report_unhealthy(std::string("health check after the swap failed: ") + health_reason(h));
}

std::vector<ContentSwapEntry> ApplianceUpdates::swaps() const {
  std::lock_guard lock(mutex_);
  return swaps_;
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
    handle_swap_news();
    deliver_pending();
    for (const update::AgentEvent& e : agent_.poll(now)) {
      say("update from " + e.source + ": " + e.message, !e.installed);
      if (e.installed && swap_) swap_->offer();  // built off the tick, taken at the next attract
    }
    std::this_thread::sleep_for(milliseconds(100));
  }
}

std::string ApplianceUpdates::status_line() const {
  auto state = update::read_state(config_.state_path());
  return state ? update::status_line(*state) : state.error().message;
}

std::string ApplianceUpdates::status_json() const {
  auto state = update::read_state(config_.state_path());
  return state ? update::status_json(*state) : std::string{};
}

Result<std::string> update_status_text(const std::filesystem::path& data_dir) {
  update::UpdateConfig config;
  config.data_dir = data_dir;
  auto state = update::read_state(config.state_path());
  if (!state) return state.error();
  return update::status_text(*state);
}

}  // namespace kiosk::firmware
