// The board's buttons, presence sensor and lamps on a GPIO chip (hal/gpio, libgpiod 1.6),
// where its [input] / [output] say backend = "gpio".
#pragma once

#include <cstdint>

#include "firmware/board/board.hpp"

namespace kiosk::firmware {

// `now_ns`: the board clock at open (the stamp of lines already active at boot).
Status open_gpio_inputs(Board& board, std::int64_t now_ns);
Status open_gpio_outputs(Board& board);

}  // namespace kiosk::firmware
