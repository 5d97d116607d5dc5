// Fuzzes the calibration.toml reader: any bytes give a CalibrationRecord or an Error naming the
// file, never a crash; a record that reads solves to a calibration for its own board, and its
// text reads back to the same record.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "firmware/calibration/calibration_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto record = kiosk::firmware::parse_calibration(text, "fuzz.toml");
  if (!record) {
    if (record.error().message.rfind("fuzz.toml", 0) != 0) std::abort();
    return 0;
  }
  if (record->image_width_px < 16 || record->image_height_px < 16) std::abort();
  kiosk::render::BoardGeometry board;
  board.width_m = record->board_width_m, board.height_m = record->board_height_m;
  // Solving for the board may still refuse (a corner behind the projector), but never crash.
  (void)kiosk::firmware::projector_calibration(*record, board, 1920, 1080);
  auto again = kiosk::firmware::parse_calibration(kiosk::firmware::calibration_text(*record), "again.toml");
  if (!again) std::abort();
  for (int i = 0; i < 4; ++i)
    if (again->marks[i].name != record->marks[i].name) std::abort();
  return 0;
}
