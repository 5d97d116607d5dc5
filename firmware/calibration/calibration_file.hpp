// calibration.toml: one on-site calibration as saved on the data partition, outside the A/B
// content slots so that a content update keeps it. It holds what was measured, not what was
// derived: the four registration marks placed (their printed names, where they are on the
// board in board metres from its lower-left corner, and where the crosshair was put on each in
// projector pixels), and the board and image size it was made for. The homography is solved
// again on load, so a file edited into a degenerate placement is refused like a bad session.
//
//   [calibration]
//   version = 1
//   board_width_m = 1.2
//   board_height_m = 0.9
//   image_width_px = 1920
//   image_height_px = 1080
//   [[mark]]                      # four, in the order lower-left, lower-right, upper-right, upper-left
//   name = "A lower-left"
//   board_m = [0.02, 0.02]
//   px = [612.0, 731.0]
//
// Errors name the file, the line and the key (runtime/config), or the marks.
#pragma once

#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "core/result.hpp"
#include "render/projection.hpp"

namespace kiosk::firmware {

inline constexpr int kCalibrationFileVersion = 1;

struct CalibrationRecord {
  double board_width_m = 0, board_height_m = 0;  // the printed board it was made on
  int image_width_px = 0, image_height_px = 0;   // the projector image it was measured in
  struct Mark {
    std::string name;                                   // as printed: "A lower-left"
    Eigen::Vector2d board_m = Eigen::Vector2d::Zero();  // from the board's lower-left corner, v up
    Eigen::Vector2d px = Eigen::Vector2d::Zero();       // in the image, x right, y down
  };
  std::array<Mark, 4> marks;
};

Result<CalibrationRecord> parse_calibration(std::string_view toml_text, const std::string& source_name);
std::string calibration_text(const CalibrationRecord& record);

// The saved calibration, or none when the file does not exist; a damaged one is an error.
Result<std::optional<CalibrationRecord>> load_calibration(const std::filesystem::path& file);
// Written atomically: a temporary file beside it, fsynced, renamed over it, the folder fsynced
// (firmware/update/durable_fs); the folder is made when missing. `before_rename` (tests) runs
// between the fsync and the rename: a save killed there leaves the old file as it was.
Status save_calibration(const std::filesystem::path& file, const CalibrationRecord& record,
                        const std::function<void()>& before_rename = {});

// Why this calibration does not fit a board of that size (differs by more than 1 mm); empty
// when it fits.
std::string board_mismatch(const CalibrationRecord& record, double board_width_m, double board_height_m);

// The renderer's calibration for `board` (its lower-left corner places the marks on the wall)
// and an image of width x height: pixels scaled per axis from the image it was measured in.
Result<render::ProjectorCalibration> projector_calibration(const CalibrationRecord& record,
                                                           const render::BoardGeometry& board, int width_px,
                                                           int height_px);

}  // namespace kiosk::firmware
