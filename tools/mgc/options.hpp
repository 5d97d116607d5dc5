// mgc's command line -> CompileOptions (separate from main so tests can check it).
#pragma once

#include <optional>
#include <string>

#include "cli/cli.hpp"
#include "mgc/compile.hpp"

namespace kiosk::mgc {

struct CommandLine {
  std::string dataset;
  std::string output;
  std::optional<std::string> report;  // --json [FILE]: "" (or "-") is stdout
  CompileOptions compile;
};

// Declares mgc's options on `cli` (the shared parser: strict numbers with their ranges; a wrapped,
// negative or partly read number used to be taken: --content-version -1 became 2^64-1).
void declare_options(cli::Parser& cli, CommandLine& c);

}  // namespace kiosk::mgc
