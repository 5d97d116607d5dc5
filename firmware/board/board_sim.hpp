// The sim board's backends (hal/sim), all played from the scenario file, and the checks only a
// simulated board can make (board_checks.hpp): the tracked visitor against the script's
// position, the speaker's recording saved beside the frames.
#pragma once

#include "firmware/board/board.hpp"

namespace kiosk::firmware {

bool board_uses_sim(const BoardConfig& config);
// Opens every interface the config serves with "sim" from `scenario`, and the sim's checks.
Status open_sim_devices(Board& board, const std::filesystem::path& scenario);
// The lamps, recorded for the report (an [output] backend of "sim"; no scenario needed).
void open_sim_outputs(Board& board);

}  // namespace kiosk::firmware
