// Running another program (ffmpeg, a script) without a shell: posix_spawnp with an argv, so a
// path with a quote, a space or a `$` is one argument and never shell syntax, and the caller
// learns whether the program failed. Tools only (nothing on the 30 fps path spawns).
#pragma once

#include <string>
#include <vector>

#include "core/result.hpp"

namespace kiosk {

// Runs argv[0] (looked up in PATH) with the arguments and waits for it. stdin is /dev/null;
// stdout and stderr go to `log_path` when given (truncated), else they are the caller's.
// Error "NAME: not found", "NAME: exited with status N (see LOG)" or "NAME: killed by signal N".
Status run_program(const std::vector<std::string>& argv, const std::string& log_path = {});

// Whether `name` is an executable file in one of PATH's folders (or, with a '/', that file).
bool program_available(const std::string& name);

}  // namespace kiosk
