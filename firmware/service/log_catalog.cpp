#include "firmware/service/log_catalog.hpp"

#include <syslog.h>

#include <array>
#include <cstdio>

#include "firmware/guide/guide_state_machine.hpp"

namespace kiosk::firmware {
namespace {

// Never change an id once shipped: operators' journal queries and alerts name them.
constexpr std::array<LogKindInfo, static_cast<std::size_t>(LogKind::kCount)> kKinds{{
    {"boot", "c88695bf58e44414bb88b2b1da1eda6e", LOG_INFO},
    {"ready", "973208e658534dd1828ab2d0494bb66a", LOG_NOTICE},
    {"state-entered", "4e357bfd54b9437db10a6f460016375b", LOG_INFO},
    {"visit-started", "ab1a43cd893144e487aa882384d12205", LOG_INFO},
    {"visit-ended", "d753b5bd85cf431c8e389150f50eac6c", LOG_INFO},
    {"request-heard", "be629f10f9dd47dba134a0cbf1693778", LOG_INFO},
    {"request-rejected", "ccde3be59e63408c973fedb9c7d6d772", LOG_INFO},
    {"overrun", "f86c0c746ec741b28c927a99d3cafafa", LOG_WARNING},
    {"depth-lost", "586833b0b12647899e67d312730a564b", LOG_WARNING},
    {"depth-back", "142c5cdcbeb148a59f8b0b40d6d669f9", LOG_NOTICE},
    {"display-lost", "d54d624a4b7448eca0b26824df15c4df", LOG_WARNING},
    {"display-back", "170d834f296a4feab2c6ff5431c612e9", LOG_NOTICE},
    {"update", "19427a4ee10b4c4383f51d4532ed6489", LOG_NOTICE},
    {"update-failed", "a32690a24555407e9c4de0f767e77569", LOG_WARNING},
    {"backend-error", "be8afaf4a1db497293020eab68bccdff", LOG_ERR},
    {"events-dropped", "7bce48a0686e42f28d0fb77a342da099", LOG_WARNING},
    {"stopping", "1fdf7b6578454dc7b38c0e7fac95ed7e", LOG_INFO},
}};

std::string number(double v, const char* format) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, v);
  return buffer;
}

// "Library (3)" when the observer had the name, "destination 3" otherwise.
std::string destination(const LogEvent& e) {
  const std::string index = std::to_string(e.a);
  return e.text[0] ? std::string(e.text) + " (" + index + ")" : "destination " + index;
}

void describe(const LogEvent& e, LogRecord& r) {
  auto field = [&r](std::string key, std::string value) { r.fields.emplace_back(std::move(key), std::move(value)); };
  switch (e.kind) {
    case LogKind::kBoot:
      r.message = "booted on content " + std::string(e.text);
      break;
    case LogKind::kReady:
      r.message = "guide on the wall, ready for visitors";
      break;
    case LogKind::kStateEntered: {
      const std::string state(state_name(static_cast<GuideState>(e.a)));
      r.message = "state " + state;
      field("KIOSK_STATE", state);
      break;
    }
    case LogKind::kVisitStarted:
      r.message = "visit: explaining the way to " + destination(e) + ", " + std::to_string(e.b) + " legs";
      field("KIOSK_DESTINATION", std::to_string(e.a));
      field("KIOSK_LEGS", std::to_string(e.b));
      break;
    case LogKind::kVisitEnded:
      r.message = "visit ended: " + destination(e) + ", " + std::to_string(e.c) + " of " + std::to_string(e.b) +
                  " legs explained, " + (e.flag ? "completed" : "interrupted") + ", " + number(e.value, "%.1f") + " s";
      field("KIOSK_DESTINATION", std::to_string(e.a));
      field("KIOSK_LEGS", std::to_string(e.b));
      field("KIOSK_LEGS_EXPLAINED", std::to_string(e.c));
      field("KIOSK_COMPLETED", e.flag ? "1" : "0");
      field("KIOSK_DURATION_S", number(e.value, "%.3f"));
      break;
    case LogKind::kRequestHeard:
      r.message = "request heard: " + destination(e) + ", confidence " + number(e.value, "%.2f");
      field("KIOSK_DESTINATION", std::to_string(e.a));
      field("KIOSK_CONFIDENCE", number(e.value, "%.3f"));
      break;
    case LogKind::kRequestRejected:
      r.message = "request rejected, confidence " + number(e.value, "%.2f");
      field("KIOSK_CONFIDENCE", number(e.value, "%.3f"));
      break;
    case LogKind::kOverrun:
      r.message = std::to_string(e.a) + " ticks overran their period (" + std::to_string(e.b) + " in all)";
      field("KIOSK_OVERRUNS", std::to_string(e.b));
      break;
    case LogKind::kDepthLost:
      r.message = "depth sensor lost: " + std::string(e.text) + "; guide on buttons only";
      break;
    case LogKind::kDepthBack:
      r.message = "depth sensor back, " + number(e.value, "%.1f") + " s down in all";
      break;
    case LogKind::kDisplayLost:
      r.message = "display output lost (outage " + std::to_string(e.a) + ")";
      break;
    case LogKind::kDisplayBack:
      r.message = "display output back, " + number(e.value, "%.1f") + " s without one in all";
      break;
    case LogKind::kUpdate:
    case LogKind::kUpdateFailed:
      r.message = std::string(e.text);
      break;
    case LogKind::kBackendError:
      r.message = std::string(e.text);
      break;
    case LogKind::kEventsDropped:
      r.message = std::to_string(e.a) + " log events dropped (queue full)";
      field("KIOSK_DROPPED", std::to_string(e.a));
      break;
    case LogKind::kStopping:
      r.message = "stopping after " + std::to_string(e.a) + " ticks, " + std::to_string(e.b) + " visits";
      break;
    case LogKind::kCount:
      break;
  }
}

}  // namespace

const LogKindInfo& log_kind_info(LogKind kind) {
  const auto i = static_cast<std::size_t>(kind);
  return kKinds[i < kKinds.size() ? i : 0];
}

LogRecord format_event(const LogEvent& e) {
  const LogKindInfo& info = log_kind_info(e.kind);
  LogRecord r;
  r.priority = info.priority;
  r.message_id = info.message_id;
  r.fields.emplace_back("KIOSK_EVENT", std::string(info.name));
  if (e.tick) r.fields.emplace_back("KIOSK_TICK", std::to_string(e.tick));
  describe(e, r);
  return r;
}

}  // namespace kiosk::firmware
