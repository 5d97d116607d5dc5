#include "cli/version.hpp"

#include "blob/format.hpp"
#include "motion/motion_format.hpp"
#include "update/bundle_format.hpp"

#ifndef KIOSK_PROJECT_VERSION
#error "KIOSK_PROJECT_VERSION is set by runtime/cli/CMakeLists.txt from project(VERSION)"
#endif

namespace kiosk::cli {

const char* project_version() { return KIOSK_PROJECT_VERSION; }

std::string version_text(const std::string& program) {
  return program + " " + project_version() + "\nformats: blob container " + std::to_string(blob::kFormatMajor) + "." +
         std::to_string(blob::kFormatMinor) + " (map.blob, motion.blob), motion sections " +
         std::to_string(motion::kMotionFormatVersion) + ", content bundle " +
         std::to_string(update::kBundleFormatVersion) + "\n";
}

}  // namespace kiosk::cli
