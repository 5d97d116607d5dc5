// mgc's command line -> CompileOptions (separate from main so tests can check it).
#pragma once

#include <string>
#include <vector>

#include "core/result.hpp"
#include "mgc/compile.hpp"

namespace kiosk::mgc {

struct CommandLine {
  std::string dataset;
  std::string output;
  std::string report;
  CompileOptions compile;
};

inline constexpr const char* kUsage =
    "usage: mgc DATASET.toml -o motion.blob [--report report.json] [--threads N]\n"
    "           [--window K] [--min-jump FRAMES] [--threshold-m METRES | --threshold-quantile Q]\n"
    "           [--align-2d] [--joint-weight NAME=W]... [--max-fingertip-error-mm MM]\n"
    "           [--content-version V]\n";

Result<CommandLine> parse_command_line(const std::vector<std::string>& args);

}  // namespace kiosk::mgc
