// On-site calibration at boot: whether to run a session (the board's [calibration]
// enter_buttons held at boot, guide-appliance --calibrate, or the content's board no longer the
// size the saved calibration was made for), the session on the board's display and buttons,
// and the calibration the renderer then takes. The board's devices are opened here through
// board/ (display and input lines only) and closed again before the appliance opens its own.
#pragma once

#include <filesystem>
#include <optional>

#include "core/result.hpp"
#include "firmware/board/board_config.hpp"
#include "firmware/calibration/calibration_file.hpp"
#include "firmware/guide/content.hpp"
#include "render/renderer.hpp"

namespace kiosk::firmware {

struct CalibrationBootOptions {
  bool asked = false;                // --calibrate
  bool simulated_clock = false;      // --fast
  std::filesystem::path scenario;    // the sim board's script
  std::filesystem::path frames_out;  // the session's frames go to <frames_out>/calibration/
  int frame_every = 1;
  // The run's update data folder (--update-data over board.toml's): where the file is when
  // board.toml's [calibration] names none.
  std::filesystem::path update_data_dir;
};

// The calibration file of this run.
std::filesystem::path calibration_file(const BoardConfig& board, const CalibrationBootOptions& options);

// The saved calibration to draw with (none: the default framing), after a session when one was
// asked for or is needed. A session left without saving keeps the old file; when the old one
// does not fit the content's board, the prompt comes back until a calibration is saved (a
// scripted board's script ending first is an error: the guide would draw off the map). A
// damaged file is reported on stderr and treated as none. On a scripted board, sessions end with
// the script (its duration_s; --seconds is the guide's run after it).
Result<std::optional<CalibrationRecord>> calibration_for_boot(const BoardConfig& board, const Content& content,
                                                              const CalibrationBootOptions& options);

// config.calibration from the record for the display's size (width/height_px of the config's
// calibration); unchanged when there is none.
Status apply_calibration(render::RendererConfig& config, const std::optional<CalibrationRecord>& record);

}  // namespace kiosk::firmware
