#include "firmware/service/system_paths.hpp"

namespace kiosk::firmware {

std::filesystem::path default_content_dir() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const std::filesystem::path beside =
        (exe.parent_path() / ".." / "share" / "guide-kiosk" / "content").lexically_normal();
    if (std::filesystem::is_directory(beside, ec)) return beside;
  }
  return kSystemContentDir;
}

}  // namespace kiosk::firmware
