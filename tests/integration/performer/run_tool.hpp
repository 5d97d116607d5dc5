// Runs a program of the build and captures its standard output and exit status.
#pragma once

#include <cstdio>
#include <string>

namespace kiosk::test {

struct ToolRun {
  int status = -1;
  std::string out;
};

inline ToolRun run_tool(const std::string& command) {
  ToolRun r;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return r;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, pipe)) > 0) r.out.append(buf, n);
  r.status = ::pclose(pipe);
  return r;
}

inline std::string performer() { return std::string(KIOSK_BIN_DIR) + "/performer"; }

}  // namespace kiosk::test
