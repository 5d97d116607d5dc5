// Content updates in the appliance (firmware/update): which content boots (A/B slots; a run on
// new content is counted, three without a health check fall back), the update agent on its own
// thread (inbox, USB sticks, an HTTP(S) channel: installs into the inactive slot, which runs
// from the next boot), and the health check: once the booted content has drawn its first
// frames the agent thread marks it good. Nothing here runs on the tick thread except
// frames_presented(), which sets a flag.
#pragma once

#include <atomic>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "core/result.hpp"
#include "firmware/guide/content.hpp"
#include "firmware/update/content_run.hpp"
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
};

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

 private:
  ApplianceUpdates(update::UpdateConfig config, update::AgentOptions agent);
  void run_agent();
  void mark_booted_content_good();

  update::UpdateConfig config_;
  update::UpdateAgent agent_;
  update::ContentChoice booted_;
  std::atomic<bool> frames_ok_{false};
  bool marked_ = false;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

// `guide-appliance --update-status --update-data DIR`: what runs and what the last attempt did.
Result<std::string> update_status_text(const std::filesystem::path& data_dir);

}  // namespace kiosk::firmware
