// Probing DRM cards into kms::Device, and the text of --list-outputs.
#include <fcntl.h>
#include <unistd.h>
#include <xf86drm.h>
#include <xf86drmMode.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <memory>

#include "hal/display_kms/drm_kms_io.hpp"

namespace kiosk::hal::kms {
namespace {

std::string connector_name(const drmModeConnector& c) {
  const char* type = drmModeGetConnectorTypeName(c.connector_type);
  return std::string(type ? type : "Unknown") + "-" + std::to_string(c.connector_type_id);
}

Mode to_mode(const drmModeModeInfo& info, int index) {
  return {info.hdisplay, info.vdisplay, static_cast<int>(info.vrefresh), (info.type & DRM_MODE_TYPE_PREFERRED) != 0,
          index};
}

Connector to_connector(int fd, const drmModeRes& res, const drmModeConnector& c) {
  Connector out;
  out.id = c.connector_id;
  out.name = connector_name(c);
  out.connected = c.connection == DRM_MODE_CONNECTED;
  for (int i = 0; i < c.count_modes; ++i) out.modes.push_back(to_mode(c.modes[i], i));
  for (int e = 0; e < c.count_encoders; ++e) {
    drmModeEncoder* encoder = drmModeGetEncoder(fd, c.encoders[e]);
    if (encoder == nullptr) continue;
    out.possible_crtcs_mask |= encoder->possible_crtcs;
    if (encoder->encoder_id == c.encoder_id) out.current_crtc_id = encoder->crtc_id;
    drmModeFreeEncoder(encoder);
  }
  (void)res;
  return out;
}

std::string driver_name(int fd) {
  drmVersion* version = drmGetVersion(fd);
  if (version == nullptr) return "?";
  std::string name(version->name, static_cast<std::size_t>(version->name_len));
  drmFreeVersion(version);
  return name;
}

}  // namespace

Result<Device> probe_card(int fd, const std::string& path,
                          std::vector<std::pair<std::uint32_t, std::vector<drmModeModeInfo>>>* mode_infos) {
  drmModeRes* res = drmModeGetResources(fd);
  if (res == nullptr)
    return make_error(path + ": drmModeGetResources failed (" + std::strerror(errno) +
                      "; a render-only node has no connectors)");
  Device device;
  device.path = path;
  device.driver = driver_name(fd);
  device.crtc_ids.assign(res->crtcs, res->crtcs + res->count_crtcs);
  if (mode_infos != nullptr) mode_infos->clear();
  for (int i = 0; i < res->count_connectors; ++i) {
    drmModeConnector* c = drmModeGetConnector(fd, res->connectors[i]);
    if (c == nullptr) continue;
    device.connectors.push_back(to_connector(fd, *res, *c));
    if (mode_infos != nullptr)
      mode_infos->emplace_back(c->connector_id, std::vector<drmModeModeInfo>(c->modes, c->modes + c->count_modes));
    drmModeFreeConnector(c);
  }
  drmModeFreeResources(res);
  return device;
}

std::vector<std::string> list_card_paths() {
  std::vector<std::string> paths;
  drmDevicePtr devices[32];
  const int count = drmGetDevices2(0, devices, 32);
  for (int i = 0; i < count; ++i) {
    if ((devices[i]->available_nodes & (1 << DRM_NODE_PRIMARY)) != 0)
      paths.emplace_back(devices[i]->nodes[DRM_NODE_PRIMARY]);
  }
  if (count > 0) drmFreeDevices(devices, count);
  std::sort(paths.begin(), paths.end());
  return paths;
}

}  // namespace kiosk::hal::kms

namespace kiosk::hal {

Result<std::string> list_kms_outputs() {
  const std::vector<std::string> paths = kms::list_card_paths();
  if (paths.empty()) return make_error("no DRM card found (no /dev/dri/card*)");
  std::string text;
  for (const std::string& path : paths) {
    const int fd = ::open(path.c_str(), O_RDWR | O_CLOEXEC);
    if (fd < 0) {
      text += path + ": cannot open (" + std::strerror(errno) + ")\n";
      continue;
    }
    auto device = kms::probe_card(fd, path, nullptr);
    const bool atomic = drmSetClientCap(fd, DRM_CLIENT_CAP_ATOMIC, 1) == 0;
    ::close(fd);
    if (!device) {
      text += device.error().message + "\n";
      continue;
    }
    text += path + ": driver " + device->driver + ", " + std::to_string(device->crtc_ids.size()) + " CRTC(s), " +
            (atomic ? "atomic" : "legacy only") + "\n";
    for (const kms::Connector& c : device->connectors) {
      text += "  " + c.name + ": " + (c.connected ? "connected" : "disconnected");
      if (!c.modes.empty()) text += ", modes " + kms::describe_modes(c);
      text += "\n";
    }
  }
  return text;
}

}  // namespace kiosk::hal
