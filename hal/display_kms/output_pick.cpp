#include "hal/display_kms/output_pick.hpp"

#include <cstdio>

namespace kiosk::hal::kms {
namespace {

std::string mode_text(const Mode& m) {
  return std::to_string(m.width_px) + "x" + std::to_string(m.height_px) + "@" + std::to_string(m.refresh_hz);
}

std::string request_text(const ModeRequest& r) {
  std::string text = std::to_string(r.width_px) + "x" + std::to_string(r.height_px);
  if (r.refresh_hz > 0) text += "@" + std::to_string(r.refresh_hz);
  return text;
}

std::string hex(std::uint32_t value) {
  char text[16];
  std::snprintf(text, sizeof text, "0x%x", value);
  return text;
}

}  // namespace

std::string describe_connectors(const Device& device) {
  if (device.connectors.empty()) return "none";
  std::string text;
  for (const Connector& c : device.connectors) {
    if (!text.empty()) text += ", ";
    text += c.name + (c.connected ? " (connected)" : " (disconnected)");
  }
  return text;
}

std::string describe_modes(const Connector& connector) {
  if (connector.modes.empty()) return "none";
  std::string text;
  for (const Mode& m : connector.modes) {
    if (!text.empty()) text += ", ";
    text += mode_text(m) + (m.preferred ? "*" : "");
  }
  return text;
}

Result<const Connector*> pick_connector(const Device& device, const std::string& name) {
  if (!name.empty()) {
    for (const Connector& c : device.connectors) {
      if (c.name != name) continue;
      if (!c.connected || c.modes.empty())
        return make_error(device.path + ": connector " + name +
                          " is not connected (connectors: " + describe_connectors(device) + ")");
      return &c;
    }
    return make_error(device.path + ": no connector " + name + " (connectors: " + describe_connectors(device) + ")");
  }
  for (const Connector& c : device.connectors)
    if (c.connected && !c.modes.empty()) return &c;
  return make_error(device.path + ": no connected connector (connectors: " + describe_connectors(device) + ")");
}

Result<Mode> pick_mode(const Connector& connector, const ModeRequest& request) {
  if (connector.modes.empty()) return make_error("connector " + connector.name + " has no modes");
  if (request.width_px == 0 && request.height_px == 0) {
    for (const Mode& m : connector.modes)
      if (m.preferred) return m;
    return connector.modes.front();  // the kernel lists the best mode first
  }
  const Mode* best = nullptr;
  for (const Mode& m : connector.modes) {
    if (m.width_px != request.width_px || m.height_px != request.height_px) continue;
    if (request.refresh_hz > 0 && m.refresh_hz != request.refresh_hz) continue;
    if (best == nullptr || m.refresh_hz > best->refresh_hz) best = &m;
  }
  if (best == nullptr)
    return make_error("connector " + connector.name + " has no mode " + request_text(request) +
                      " (modes: " + describe_modes(connector) + ")");
  return *best;
}

Result<OutputChoice> pick_output(const Device& device, const std::string& connector_name, const ModeRequest& request) {
  auto connector = pick_connector(device, connector_name);
  if (!connector) return connector.error();
  const Connector& c = **connector;
  auto mode = pick_mode(c, request);
  if (!mode) return make_error(device.path + ": " + mode.error().message);
  OutputChoice choice{c.id, c.name, *mode, 0, 0};
  for (std::size_t i = 0; i < device.crtc_ids.size(); ++i) {
    const bool current = c.current_crtc_id != 0 && device.crtc_ids[i] == c.current_crtc_id;
    if (current) {
      choice.crtc_id = device.crtc_ids[i];
      choice.crtc_index = static_cast<int>(i);
      return choice;
    }
  }
  for (std::size_t i = 0; i < device.crtc_ids.size() && i < 32; ++i) {
    if ((c.possible_crtcs_mask >> i) & 1u) {
      choice.crtc_id = device.crtc_ids[i];
      choice.crtc_index = static_cast<int>(i);
      return choice;
    }
  }
  return make_error(device.path + ": connector " + c.name + " can be driven by none of the " +
                    std::to_string(device.crtc_ids.size()) + " CRTCs (possible mask " + hex(c.possible_crtcs_mask) +
                    ")");
}

}  // namespace kiosk::hal::kms
