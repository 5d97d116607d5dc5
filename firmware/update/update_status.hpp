// What the appliance reports about content updates: which slot and version run, whether the
// content is on trial, the fallback, and what the last attempt did. Text for
// `guide-appliance --update-status` / `kiosk-update status`, JSON for the report, and one line
// for systemd's STATUS=.
#pragma once

#include <string>

#include "firmware/update/slot_state.hpp"

namespace kiosk::update {

std::string status_text(const SlotState& state);
std::string status_json(const SlotState& state);
// One line for systemd STATUS=: slot, version, the last attempt (and why, for a refusal or a
// rollback).
std::string status_line(const SlotState& state);

}  // namespace kiosk::update
