// Fuzzes the board.toml reader: any bytes give a BoardConfig or an Error naming the file,
// never a crash; a config that reads has names for all its lines and a sane display.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "firmware/board/board_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto board = kiosk::firmware::parse_board_config(text, "fuzz.toml");
  if (!board) {
    if (board.error().message.rfind("fuzz.toml", 0) != 0) std::abort();
    return 0;
  }
  for (const auto& line : board->lines)
    if (line.name.empty()) std::abort();
  if (board->display_width_px < 16 || board->display_height_px < 16) std::abort();
  return 0;
}
