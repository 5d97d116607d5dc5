// [depth] backend = "kinect2": the Kinect v2 over libusb (hal/kinect2), found by depth.serial
// (or the only one), its decoder's filters from depth.bilateral_filter / depth.edge_filter, its
// pose from the mount keys. A sensor that is missing or refuses at boot fails the boot, naming
// the key; one unplugged later is reported by its reads and comes back on its own.
#pragma once

#include "core/result.hpp"
#include "firmware/board/board.hpp"

namespace kiosk::firmware {

Status open_kinect2_depth(Board& board);

}  // namespace kiosk::firmware
