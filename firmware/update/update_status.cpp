#include "firmware/update/update_status.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>

namespace kiosk::update {
namespace {

std::string last_attempt(const Attempt& a) {
  if (a.outcome == Outcome::none) return "none";
  std::string s = std::string(outcome_name(a.outcome));
  if (a.version) s += " v" + std::to_string(a.version);
  if (!a.source.empty()) s += " from " + a.source;
  if (!a.time.empty()) s += " at " + a.time;
  if (!a.message.empty()) s += ": " + a.message;
  return s;
}

}  // namespace

std::string status_text(const SlotState& s) {
  std::string t = "content: v" + std::to_string(s.active_version) + " in slot " + slot_name(s.active);
  if (s.trial) t += " (on trial, run " + std::to_string(s.boot_attempts) + ")";
  t += "\nfallback: ";
  t += s.has_previous ? "v" + std::to_string(s.previous_version) + " in slot " + slot_name(s.previous) : "none";
  t += "\nhighest installed: v" + std::to_string(s.highest_version);
  t += "\nlast attempt: " + last_attempt(s.last) + "\n";
  return t;
}

std::string status_json(const SlotState& s) {
  nlohmann::json j;
  j["slot"] = slot_name(s.active);
  j["version"] = s.active_version;
  j["trial"] = s.trial;
  j["trial_runs"] = s.boot_attempts;
  j["fallback"] = s.has_previous ? nlohmann::json{{"slot", slot_name(s.previous)}, {"version", s.previous_version}}
                                 : nlohmann::json(nullptr);
  j["highest_version"] = s.highest_version;
  j["last_attempt"] = {{"outcome", outcome_name(s.last.outcome)},
                       {"version", s.last.version},
                       {"source", s.last.source},
                       {"time", s.last.time},
                       {"message", s.last.message}};
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";  // a reason may hold any bytes
}

std::string status_line(const SlotState& s) {
  std::string t = "content v" + std::to_string(s.active_version) + " (slot " + slot_name(s.active) +
                  (s.trial ? ", trial" : "") + ")";
  if (s.last.outcome != Outcome::none)
    t += "; last update: " + std::string(outcome_name(s.last.outcome)) + " v" + std::to_string(s.last.version);
  // A refusal or a rollback says why (an operator reading `systemctl status` needs the cause),
  // on one line: a newline would start another assignment in the notify datagram. The
  // notifier cuts a line too long for one datagram.
  if ((s.last.outcome == Outcome::refused || s.last.outcome == Outcome::rolled_back) && !s.last.message.empty()) {
    std::string why = s.last.message;
    std::replace(why.begin(), why.end(), '\n', ' ');
    t += ": " + why;
  }
  return t;
}

}  // namespace kiosk::update
