// Plain copies of what the kernel reports about a DRM device (no libdrm types), so the picking
// logic and the presentation state machine can be tested with hand-written devices.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace kiosk::hal::kms {

struct Mode {
  int width_px = 0;
  int height_px = 0;
  int refresh_hz = 0;
  bool preferred = false;
  int index = 0;  // position in the connector's mode list (the real backend's drmModeModeInfo)
};

struct Connector {
  std::uint32_t id = 0;
  std::string name;  // "HDMI-A-1": type name + "-" + type id, as the kernel names it
  bool connected = false;
  std::uint32_t current_crtc_id = 0;      // CRTC of the current encoder (0: none)
  std::uint32_t possible_crtcs_mask = 0;  // union of its encoders' possible_crtcs (res indices)
  std::vector<Mode> modes;
};

struct Device {
  std::string path;  // "/dev/dri/card0"
  std::string driver;
  std::vector<std::uint32_t> crtc_ids;  // in resource order: bit i of possible_crtcs = crtc_ids[i]
  std::vector<Connector> connectors;
};

// The output chosen on a device: connector, mode, CRTC.
struct OutputChoice {
  std::uint32_t connector_id = 0;
  std::string connector_name;
  Mode mode;
  std::uint32_t crtc_id = 0;
  int crtc_index = 0;
};

}  // namespace kiosk::hal::kms
