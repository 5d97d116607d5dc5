// Content updates in the appliance (firmware/update): which content boots (A/B slots; a run on
// new content is counted, three without a health check fall back), the update agent on its own
// thread (inbox, USB sticks, an HTTP(S) channel: installs into the inactive slot), the hot swap
// (ContentSwap<GuideBuild>: the loader thread builds the new Guide, the tick takes it at the
// next attract state) and the health checks: once content has drawn its first frames the agent
// thread marks it good; a swapped content that fails its check is rolled back. On the tick
// thread only the calls marked so run: atomic exchanges and flags, no lock, no allocation.
#pragma once

#include <array>
#include <atomic>
#include <filesystem>
#include <functional>
#include <mutex>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "core/result.hpp"
#include "firmware/board/board_config.hpp"
#include "firmware/guide/content.hpp"
#include "firmware/guide/guide_build.hpp"
#include "firmware/report/run_report.hpp"
#include "firmware/update/content_run.hpp"
#include "firmware/update/content_swap.hpp"
#include "firmware/update/update_agent.hpp"

namespace kiosk::firmware {

struct ApplianceUpdateOptions {
  std::filesystem::path data_dir;           // empty: updates off, --content runs as before
  std::vector<std::filesystem::path> keys;  // trusted public keys (several: rotation)
  std::filesystem::path inbox;              // empty: none
  bool usb = false;                         // bundles at the root of newly mounted filesystems
  std::string channel_url;                  // empty: no fleet channel
  std::string pinned_ca;                    // PEM; empty: the system's CAs
  bool allow_rollback_bundles = false;
  std::uint32_t http_interval_s = 0;  // how often the channel is asked; 0: the board's (15 min)
};

// board.toml's [update] with the command line's --update-* flags over it: a flag given wins
// (paths, the URL, the interval, the key list as a whole); --update-usb and
// --update-allow-rollback switch on what the board leaves off.
ApplianceUpdateOptions merged_update_options(const BoardUpdateConfig& board, const ApplianceUpdateOptions& flags);

// Why a swapped content failed its health check (set on the tick thread, worded off it).
enum class SwapHealth : std::uint8_t { pending, healthy, route_unplanned, pose_not_finite, render_failed };

// The firmware's own version, compared with a bundle's min-firmware (the project's version).
const char* firmware_version();

class ApplianceUpdates {
 public:
  static Result<std::unique_ptr<ApplianceUpdates>> open(const ApplianceUpdateOptions& options,
                                                        const std::filesystem::path& factory_content);
  ~ApplianceUpdates();
  ApplianceUpdates(const ApplianceUpdates&) = delete;
  ApplianceUpdates& operator=(const ApplianceUpdates&) = delete;

  // Boot: loads the content to run (counted as a trial run when it is new); content that fails
  // to load is rolled back, with the reason recorded, and the fallback is loaded instead.
  Result<Content> load_boot_content();
  // The agent's thread: sources polled, bundles installed, the health check recorded.
  void start_agent();
  // Tick thread, once the booted content's first frames are presented: a flag, nothing more.
  void frames_presented() { frames_ok_.store(true, std::memory_order_release); }
  // One line for systemd's STATUS= (slot, version, last attempt).
  std::string status_line() const;
  // The state as JSON (the report's "content_update").
  std::string status_json() const;

  // --- hot swap ---
  using Builder = std::function<Result<std::unique_ptr<GuideBuild>>(const update::ContentChoice&)>;
  using StatusSink = std::function<void(const std::string&)>;  // systemd STATUS= (any thread)
  // Before start_agent(): content installed from now on is built by `build` on the loader thread
  // and offered to the tick; without it, installed content runs from the next boot. What the
  // agent and the swap do goes to `log` (the event log) when given, to stderr otherwise.
  using LogLine = std::function<void(const std::string& line, bool failed)>;
  void enable_hot_swap(Builder build, StatusSink status, LogLine log = {});
  // A bundle the sim board delivers (a scenario's [[event]]): copied into the inbox by the
  // agent thread (as a hidden .part file, then renamed). Not on the tick thread.
  void deliver(const std::filesystem::path& bundle);

  // Tick thread: the next content, when the loader has built one (an atomic exchange).
  std::unique_ptr<GuideBuild> take_ready() { return swap_ ? swap_->take_ready() : nullptr; }
  // Tick thread: content no longer used, freed on the loader thread.
  void retire(std::unique_ptr<GuideBuild> old) {
    if (swap_) swap_->retire(std::move(old));
  }
  // Tick thread: content `build` runs from `tick`; the timings are clock times. Plain stores
  // into a slot made at open, then a flag: the agent thread logs and reports it.
  void swapped(const GuideBuild& build, std::uint64_t tick, double after_attract_s, double ready_to_swap_s);
  // Tick thread: the health check of the content swapped in last is done.
  void swap_health(SwapHealth h) { health_.store(h, std::memory_order_release); }
  // The swaps so far (after the loop).
  std::vector<ContentSwapEntry> swaps() const;

 private:
  ApplianceUpdates(update::UpdateConfig config, update::AgentOptions agent);
  void run_agent();
  void mark_booted_content_good();
  void handle_swap_news();
  void deliver_pending();
  void say(const std::string& line, bool failed = false);

  update::UpdateConfig config_;
  update::UpdateAgent agent_;
  update::ContentChoice booted_;
  std::atomic<bool> frames_ok_{false};
  bool marked_ = false;
  std::atomic<bool> stop_{false};

  std::unique_ptr<update::ContentSwap<GuideBuild>> swap_;
  StatusSink status_sink_;
  LogLine log_sink_;
  mutable std::mutex mutex_;  // swaps_, deliveries_, status_sink_ and log_sink_ calls
  std::vector<ContentSwapEntry> swaps_;
  std::vector<std::filesystem::path> deliveries_;
  // Written by the tick thread before swap_seq_ is bumped; read by the agent after.
  struct SwapNote {
    std::uint64_t tick = 0, version = 0;
    std::array<char, 16> slot{};
    double after_attract_s = 0, ready_to_swap_s = 0, build_s = 0;
  } note_;
  std::atomic<std::uint64_t> swap_seq_{0};
  std::uint64_t swaps_seen_ = 0;
  std::atomic<SwapHealth> health_{SwapHealth::pending};
  std::thread thread_;
};

// `guide-appliance --update-status --update-data DIR`: what runs and what the last attempt did.
Result<std::string> update_status_text(const std::filesystem::path& data_dir);

}  // namespace kiosk::firmware
