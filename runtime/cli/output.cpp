#include "cli/output.hpp"

#include <cstdio>

#include "core/file_io.hpp"

namespace kiosk::cli {

bool is_stdout(std::string_view path) { return path.empty() || path == "-"; }

Status check_output(const std::string& path) { return is_stdout(path) ? Status{} : check_output_path(path); }

Status write_output(const std::string& path, const std::string& text) {
  const std::string line = text.empty() || text.back() != '\n' ? text + "\n" : text;
  if (!is_stdout(path)) return write_file_atomic(path, line);
  if (std::fwrite(line.data(), 1, line.size(), stdout) != line.size() || std::fflush(stdout) != 0)
    return make_error("stdout: cannot write the report");
  return {};
}

}  // namespace kiosk::cli
