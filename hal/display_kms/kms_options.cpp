// Board values for the KMS display, checked: what board.toml's [display] keys turn into.
#include <cstdio>

#include "hal/display_kms/kms_display.hpp"

namespace kiosk::hal {

Result<Rotation> kms_rotation_from_degrees(int degrees) {
  switch (degrees) {
    case 0:
      return Rotation::k0;
    case 90:
      return Rotation::k90;
    case 180:
      return Rotation::k180;
    case 270:
      return Rotation::k270;
  }
  return make_error(std::to_string(degrees) + " is not a rotation (0, 90, 180 or 270 degrees)");
}

Result<KmsApi> kms_api_from_name(const std::string& name) {
  if (name == "auto") return KmsApi::kAuto;
  if (name == "atomic") return KmsApi::kAtomic;
  if (name == "legacy") return KmsApi::kLegacy;
  return make_error("\"" + name + "\" is not a KMS API (auto, atomic or legacy)");
}

Status kms_mode_from_text(const std::string& text, KmsDisplayOptions& options) {
  if (text == "preferred") {
    options.width_px = options.height_px = options.refresh_hz = 0;
    return {};
  }
  int w = 0, h = 0, hz = 0, used = 0;
  const bool with_refresh = std::sscanf(text.c_str(), "%dx%d@%d%n", &w, &h, &hz, &used) == 3;
  if (!with_refresh) {
    hz = 0;
    used = 0;
    if (std::sscanf(text.c_str(), "%dx%d%n", &w, &h, &used) != 2) used = -1;
  }
  const bool sane = w > 0 && h > 0 && w <= 16384 && h <= 16384 && hz >= 0 && hz <= 1000;
  if (used != static_cast<int>(text.size()) || !sane)
    return make_error("\"" + text + "\" is not a mode (WIDTHxHEIGHT, WIDTHxHEIGHT@HZ or preferred)");
  options.width_px = w;
  options.height_px = h;
  options.refresh_hz = hz;
  return {};
}

}  // namespace kiosk::hal
