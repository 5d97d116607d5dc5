#include "firmware/service/system_paths.hpp"

namespace kiosk::firmware {
namespace {

// <exe dir>/../<relative> when it exists, else empty.
std::filesystem::path beside_program(const std::filesystem::path& relative) {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  const std::filesystem::path beside = (exe.parent_path().parent_path() / relative).lexically_normal();
  return std::filesystem::exists(beside, ec) ? beside : std::filesystem::path();
}

}  // namespace

std::filesystem::path default_board_file() {
  std::filesystem::path p = beside_program("etc/guide-kiosk/board.toml");
  return p.empty() ? std::filesystem::path(kSystemBoardFile) : p;
}

std::filesystem::path default_content_dir() {
  std::filesystem::path p = beside_program("share/guide-kiosk/content");
  return p.empty() ? std::filesystem::path(kSystemContentDir) : p;
}

}  // namespace kiosk::firmware
