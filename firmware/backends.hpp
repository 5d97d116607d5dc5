// The board's HAL backends, chosen by board.toml: on the sim board every interface is served
// by hal/sim, driven by the scenario file; the display is EGL offscreen. Real backends
// (gpio, kinect2, v4l2, alsa, KMS) plug in here behind the same interfaces.
#pragma once

#include <memory>

#include "appliance_parts.hpp"

namespace kiosk::firmware {

void open_clock_and_notifier(ApplianceParts& parts);
// The display (and its GL context, current on the calling thread: the tick's thread).
Status open_display(ApplianceParts& parts);
// Buttons, presence, depth camera, microphone and speaker.
Status open_sensors_and_sound(ApplianceParts& parts);

}  // namespace kiosk::firmware
