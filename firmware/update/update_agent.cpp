#include "firmware/update/update_agent.hpp"

#include <chrono>
#include <thread>

#include "firmware/update/installer.hpp"

namespace kiosk::update {

UpdateAgent::UpdateAgent(UpdateConfig config, AgentOptions options)
    : config_(std::move(config)), options_(std::move(options)), usb_(options_.mountinfo) {
  if (options_.http) puller_.emplace(*options_.http);
}

Status UpdateAgent::start() { return options_.usb ? usb_.start() : Status{}; }

AgentEvent UpdateAgent::install(const std::filesystem::path& bundle, const std::string& source) {
  auto done = install_bundle(config_, bundle, source);
  if (!done) return {source, false, 0, done.error().message};
  return {source, true, done->version,
          "installed v" + std::to_string(done->version) + " into slot " + slot_name(done->slot)};
}

void UpdateAgent::poll_http(std::uint64_t now_ms, std::vector<AgentEvent>& events) {
  const std::string source = "http:" + options_.http->url;
  PullResult pulled = puller_->fetch();
  if (pulled.outcome == PullOutcome::failed) {
    events.push_back({source, false, 0, pulled.message});
    next_http_ms_ = now_ms + puller_->next_delay_ms();
    return;
  }
  next_http_ms_ = now_ms + options_.http_interval_ms;
  if (pulled.outcome == PullOutcome::not_modified) return;
  events.push_back({source, false, 0, "downloaded: " + pulled.message});
  events.push_back(install(pulled.bundle, source));
  puller_->forget_download();
}

std::vector<AgentEvent> UpdateAgent::poll(std::uint64_t now_ms) {
  std::vector<AgentEvent> events;
  // Content on trial waits for its health check, and bundles wait with it (untouched: an inbox
  // file stays, a stick stays "newly mounted", the channel is not asked).
  if (auto state = read_state(config_.state_path()); state && state->trial) return events;
  if (now_ms >= next_local_ms_) {
    next_local_ms_ = now_ms + options_.local_interval_ms;
    if (!options_.inbox.empty())
      for (const auto& bundle : bundles_in(options_.inbox)) {
        events.push_back(install(bundle, "inbox:" + bundle.string()));
        std::error_code ec;
        std::filesystem::remove(bundle, ec);  // tried once; the state says how it went
      }
    if (options_.usb) {
      auto found = usb_.poll();
      if (!found) events.push_back({"usb", false, 0, found.error().message});
      else
        for (const auto& bundle : *found) events.push_back(install(bundle, "usb:" + bundle.string()));
    }
  }
  if (puller_ && now_ms >= next_http_ms_) poll_http(now_ms, events);
  return events;
}

std::uint64_t UpdateAgent::next_poll_ms(std::uint64_t now_ms) const {
  std::uint64_t next = next_local_ms_;
  if (puller_) next = std::min(next, next_http_ms_);
  return next > now_ms ? next - now_ms : 0;
}

void UpdateAgent::run(const std::atomic<bool>& stop, const std::function<void(const AgentEvent&)>& on_event) {
  using namespace std::chrono;
  const auto t0 = steady_clock::now();
  const auto now_ms = [&] {
    return static_cast<std::uint64_t>(duration_cast<milliseconds>(steady_clock::now() - t0).count());
  };
  while (!stop.load()) {
    for (const AgentEvent& e : poll(now_ms())) on_event(e);
    const std::uint64_t wait = std::min<std::uint64_t>(next_poll_ms(now_ms()), 100);
    std::this_thread::sleep_for(milliseconds(wait));
  }
}

}  // namespace kiosk::update
