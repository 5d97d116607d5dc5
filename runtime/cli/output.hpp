// Where a program's machine-readable report goes by the convention `--json [FILE]`: given
// without FILE (or as "-") it is stdout, otherwise FILE, written atomically (temporary, fsync,
// rename) so a failed run never leaves half a report.
#pragma once

#include <string>
#include <string_view>

#include "core/result.hpp"

namespace kiosk::cli {

// Whether `--json`'s value means stdout ("" or "-").
bool is_stdout(std::string_view path);

// Before the work: whether the file can be written later (stdout always can).
Status check_output(const std::string& path);

// The text (with a final newline added when missing) to stdout or to the file.
Status write_output(const std::string& path, const std::string& text);

}  // namespace kiosk::cli
