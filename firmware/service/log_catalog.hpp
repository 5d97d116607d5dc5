// The journal's view of each LogKind: a stable MESSAGE_ID (128 bits, fixed forever per kind, so
// `journalctl MESSAGE_ID=...` finds every such line across versions), a syslog priority, and
// the record's wording and structured fields (KIOSK_*). Formatting allocates: it runs on the
// logger thread, never in the tick.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "firmware/service/log_event.hpp"

namespace kiosk::firmware {

struct LogKindInfo {
  std::string_view name;        // KIOSK_EVENT=, e.g. "visit-ended"
  std::string_view message_id;  // 32 lowercase hex digits
  int priority;                 // LOG_ERR .. LOG_DEBUG (syslog.h)
};

const LogKindInfo& log_kind_info(LogKind kind);

struct LogRecord {
  int priority = 6;
  std::string_view message_id;
  std::string message;                                      // MESSAGE=
  std::vector<std::pair<std::string, std::string>> fields;  // KIOSK_EVENT, KIOSK_TICK, KIOSK_DESTINATION, ...
};

LogRecord format_event(const LogEvent& event);

}  // namespace kiosk::firmware
