// Where an installed appliance finds its files when the command line names none (never
// relative to the working directory):
//   board:        <program>/../etc/guide-kiosk/board.toml, else /etc/guide-kiosk/board.toml
//                 (the installer's copy, edited per box)
//   content:      <program>/../share/guide-kiosk/content     (/usr/share/guide-kiosk/content for a
//                 program in /usr/bin; `cmake --install` puts the built blobs there; relocatable,
//                 so an install under any prefix or DESTDIR finds its own)
//   update data:  /var/lib/guide-kiosk                       (the A/B slots and their state, when
//                 board.toml's [update] names sources but no data_dir)
//   calibration:  <update data>/calibration.toml             (board.toml's [calibration] file; beside,
//                 not inside, the content slots)
#pragma once

#include <filesystem>

namespace kiosk::firmware {

inline constexpr const char* kSystemBoardFile = "/etc/guide-kiosk/board.toml";
inline constexpr const char* kSystemContentDir = "/usr/share/guide-kiosk/content";
inline constexpr const char* kSystemUpdateDataDir = "/var/lib/guide-kiosk";
inline constexpr const char* kCalibrationFileName = "calibration.toml";

// The board beside the running program (<exe dir>/../etc/guide-kiosk/board.toml: an install
// under a prefix), else kSystemBoardFile.
std::filesystem::path default_board_file();
// The content beside the running program (<exe dir>/../share/guide-kiosk/content), else
// kSystemContentDir.
std::filesystem::path default_content_dir();

}  // namespace kiosk::firmware
