// The update agent: looks at every source in turn and installs what it finds, one bundle at a
// time, on its own thread (never the tick thread). Sources: the inbox folder, USB sticks
// (newly mounted filesystems), and an HTTP(S) channel pulled every poll interval, with backoff
// after failures. The installer records every attempt in the state; on_event() hears them too.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/result.hpp"
#include "firmware/update/http_pull.hpp"
#include "firmware/update/local_sources.hpp"
#include "firmware/update/update_config.hpp"

namespace kiosk::update {

struct AgentOptions {
  std::filesystem::path inbox;  // empty: no inbox
  bool usb = false;
  std::filesystem::path mountinfo = "/proc/self/mountinfo";
  std::optional<PullOptions> http;  // nullopt: no channel
  std::uint32_t http_interval_ms = 15 * 60 * 1000;
  std::uint32_t local_interval_ms = 1000;  // inbox and USB
};

struct AgentEvent {
  std::string source;      // "inbox:FILE", "usb:FILE", "http:URL"
  bool installed = false;  // false: refused or failed (message says why)
  std::uint64_t version = 0;
  std::string message;
};

class UpdateAgent {
 public:
  UpdateAgent(UpdateConfig config, AgentOptions options);

  Status start();
  const AgentOptions& options() const { return options_; }
  // One round over the sources at time now_ms (any monotonic milliseconds); none while the
  // running content is on trial.
  std::vector<AgentEvent> poll(std::uint64_t now_ms);
  // How long to sleep before the next round worth doing.
  std::uint64_t next_poll_ms(std::uint64_t now_ms) const;
  // Polls until `stop` (checked at least every 100 ms), reporting each event.
  void run(const std::atomic<bool>& stop, const std::function<void(const AgentEvent&)>& on_event);

 private:
  AgentEvent install(const std::filesystem::path& bundle, const std::string& source);
  void poll_http(std::uint64_t now_ms, std::vector<AgentEvent>& events);

  UpdateConfig config_;
  AgentOptions options_;
  UsbWatcher usb_;
  std::optional<HttpPuller> puller_;
  std::uint64_t next_http_ms_ = 0;
  std::uint64_t next_local_ms_ = 0;
};

}  // namespace kiosk::update
