// Running build/bin/guide-appliance from a test: the sim board, the default content, a
// scenario; the exit code, what it printed and the report.
#pragma once

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

namespace kiosk::testing {

inline const std::string kAppliance = std::string(KIOSK_BIN_DIR) + "/guide-appliance";
inline const std::string kSimBoard = std::string(KIOSK_SOURCE_DIR) + "/board/sim/board.toml";
inline const std::string kContent = std::string(KIOSK_BUILD_DIR) + "/data";
inline const std::string kScenarios = std::string(KIOSK_SOURCE_DIR) + "/tests/scenarios";

struct ApplianceRun {
  int exit_code = -1;
  std::string output;
};

inline ApplianceRun run_command(const std::string& command) {
  ApplianceRun r;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return r;
  char buffer[4096];
  while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) r.output.append(buffer, n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

inline std::filesystem::path scratch_dir(const std::string& name) {
  auto dir = std::filesystem::path(KIOSK_BUILD_DIR) / "test-out" / "appliance" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline nlohmann::json read_json(const std::filesystem::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in, nullptr, false);
}

}  // namespace kiosk::testing
