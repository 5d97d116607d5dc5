// Picking the connector, mode and CRTC on a probed device: pure functions over kms::Device.
// Errors are for a person configuring a board: they say what was asked for and what exists.
#pragma once

#include <string>

#include "core/result.hpp"
#include "hal/display_kms/kms_types.hpp"

namespace kiosk::hal::kms {

struct ModeRequest {
  int width_px = 0;  // 0 with height 0: the preferred mode
  int height_px = 0;
  int refresh_hz = 0;  // 0: the highest refresh of the asked size
};

// The named connector (must be connected), or the first connected one with modes.
Result<const Connector*> pick_connector(const Device& device, const std::string& name);

// The asked size (and refresh) or, with none asked, the preferred mode (else the first).
Result<Mode> pick_mode(const Connector& connector, const ModeRequest& request);

// The connector's current CRTC when it has one, else the first in its possible mask.
Result<OutputChoice> pick_output(const Device& device, const std::string& connector_name, const ModeRequest& request);

// "Virtual-1 (connected), HDMI-A-1 (disconnected)": for error messages.
std::string describe_connectors(const Device& device);
// "1280x800@75*, 1920x1080@60": * marks the preferred mode.
std::string describe_modes(const Connector& connector);

}  // namespace kiosk::hal::kms
