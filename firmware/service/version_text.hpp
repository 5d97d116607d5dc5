// `guide-appliance --version`: the program's version, the blob formats it reads, and the
// content it would run (each blob's content version and build id), so that a support call can
// say exactly what is on the box.
#pragma once

#include <filesystem>
#include <string>

namespace kiosk::firmware {

std::string version_text(const std::filesystem::path& content_dir);

}  // namespace kiosk::firmware
