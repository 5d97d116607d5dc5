// `guide-appliance --check-config BOARD`: for installers, before the service is started. Reads
// board.toml (unknown keys, bad values: file, line and key), maps and validates the content's
// blobs, plans every destination's route, makes the guide over them (the board's lines give a
// way to choose on this map, the motion graph has what the player needs), and checks that the
// files board.toml names exist (update keys, CA). Opens no device: the backends are checked by
// name (the config reader knows the ones compiled in), not by use.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace kiosk::firmware {

struct ConfigCheck {
  std::vector<std::string> errors;  // "FILE: KEY: what is wrong" or "FILE: what is wrong"
  std::vector<std::string> notes;   // what was checked, for the installer's log
  bool ok() const { return errors.empty(); }
};

ConfigCheck check_config(const std::filesystem::path& board, const std::filesystem::path& content);

// The command: prints notes to stdout, errors to stderr ("guide-appliance: ..."), returns the
// exit code (0 all good, 1 anything wrong).
int run_check_config(const std::filesystem::path& board, const std::filesystem::path& content);

}  // namespace kiosk::firmware
