// The board's microphone and speaker on ALSA, where its [audio] names "alsa".
#pragma once

#include "firmware/board/board.hpp"

namespace kiosk::firmware {

Status open_alsa_audio(Board& board);

}  // namespace kiosk::firmware
