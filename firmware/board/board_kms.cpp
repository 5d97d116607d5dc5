#include "firmware/board/board_kms.hpp"

#include "hal/display_kms/kms_display.hpp"

namespace kiosk::firmware {

Status open_kms_display(Board& board) {
  const BoardConfig& c = board.config;
  hal::KmsDisplayOptions options;
  options.device = c.display_device;
  options.connector = c.display_connector;
  // The config reader has checked these three already.
  if (Status s = hal::kms_mode_from_text(c.display_mode, options); !s) return s;
  auto rotation = hal::kms_rotation_from_degrees(c.display_rotation_deg);
  if (!rotation) return rotation.error();
  auto api = hal::kms_api_from_name(c.display_api);
  if (!api) return api.error();
  options.mounting = {*rotation, c.display_mirror};
  options.api = *api;
  auto display = hal::open_kms_display(options);
  if (!display)
    return make_error(c.source.string() + ": [display] backend \"kms\" (device \"" + c.display_device +
                      "\", connector \"" + c.display_connector + "\", mode \"" + c.display_mode +
                      "\"): " + display.error().message);
  // The rest of the firmware (calibration, poster) sizes itself from these: the mode decides.
  const hal::DisplaySize size = (*display)->size();
  board.config.display_width_px = size.width_px;
  board.config.display_height_px = size.height_px;
  board.display = std::move(*display);
  return {};
}

}  // namespace kiosk::firmware
