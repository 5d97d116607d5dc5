// The board's display on DRM/KMS, where its [display] names backend "kms" (hal/display_kms).
#pragma once

#include "firmware/board/board.hpp"

namespace kiosk::firmware {

// Opens the card, connector, mode and mounting board.toml names; an error says which key's
// device or connector is missing and which exist.
Status open_kms_display(Board& board);

}  // namespace kiosk::firmware
