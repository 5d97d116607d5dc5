// LogEvent: one thing worth a line in the journal, as a fixed-size record that the tick can
// copy into a queue without allocating (numbers, and a short text for errors and update news
// that come from outside the tick). log_catalog.hpp gives each kind its MESSAGE_ID, priority
// and wording; event_logger.hpp carries records to the sink on its own thread.
#pragma once

#include <algorithm>
#include <cstdint>
#include <string_view>

namespace kiosk::firmware {

enum class LogKind : std::uint8_t {
  kBoot,             // content versions and build ids at boot (text: the versions)
  kReady,            // READY=1 sent: the guide is on the wall
  kStateEntered,     // a: the GuideState entered
  kVisitStarted,     // a: destination, b: legs
  kVisitEnded,       // a: destination, b: legs, c: legs explained, flag: completed, value: seconds
  kRequestHeard,     // a: destination, value: confidence
  kRequestRejected,  // value: confidence
  kOverrun,          // a: overruns since the last such line, b: overruns in all
  kDepthLost,        // text: the backend's reason
  kDepthBack,        // value: seconds down in all
  kDisplayLost,      // a: outages in all
  kDisplayBack,      // value: seconds without an output in all
  kUpdate,           // text: what the update agent or the hot swap did
  kUpdateFailed,     // text: a bundle refused, an install or a delivery failed
  kBackendError,     // text: a backend's error (lamps, speech, recordings)
  kEventsDropped,    // a: events lost because the queue was full
  kStopping,         // a: ticks, b: visits
  kCount,
};

struct LogEvent {
  static constexpr std::size_t kTextBytes = 200;
  LogKind kind = LogKind::kBoot;
  std::uint64_t tick = 0;
  std::int64_t a = 0, b = 0, c = 0;
  double value = 0;
  bool flag = false;
  char text[kTextBytes] = {};  // NUL-terminated, cut at kTextBytes - 1

  void set_text(std::string_view s) {
    const std::size_t n = std::min(s.size(), kTextBytes - 1);
    std::copy_n(s.data(), n, text);
    text[n] = '\0';
  }
};

}  // namespace kiosk::firmware
