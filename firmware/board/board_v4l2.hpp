// The board's depth camera on V4L2 (hal/v4l2: a RealSense D4xx's Z16 node through uvcvideo),
// where its [depth] says backend = "v4l2".
#pragma once

#include "firmware/board/board.hpp"

namespace kiosk::firmware {

Status open_v4l2_depth(Board& board);

}  // namespace kiosk::firmware
