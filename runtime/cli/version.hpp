// What `--version` prints for every program: the project's version (CMake's project(VERSION))
// and the versions of the formats it reads and writes, so an operator can tell which firmware
// and tools belong together.
#pragma once

#include <string>

namespace kiosk::cli {

// "1.2.3": the project version the build was configured with.
const char* project_version();

// "PROGRAM 0.1.0\nblob container 1.0 (map.blob, motion.blob), motion sections 1, bundle 1\n"
std::string version_text(const std::string& program);

}  // namespace kiosk::cli
