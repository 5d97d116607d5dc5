// The board's buttons and presence line as the guide reads them: each line's raw edges through
// the debouncer (runtime/input), then by its role ("up", "down", "select", "back", "talk",
// "presence", "dest:<id>") into the tick's StateInputs. Buffers are fixed at construction.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "core/result.hpp"
#include "firmware/board/board_config.hpp"
#include "firmware/guide/guide_state_machine.hpp"
#include "hal/input_lines.hpp"
#include "input/debouncer.hpp"
#include "map/map_view.hpp"

namespace kiosk::firmware {

// Which board line does what (-1: the board has no such line).
struct LineRoles {
  int up = -1, down = -1, select = -1, back = -1, talk = -1, presence = -1;
  std::vector<int> destination_of_line;  // "dest:<id>" lines: the destination index, else -1
};

// The roles of the board's lines for this map; refused when a "dest:" line names no
// destination or when a visitor could not choose anything with the lines there are.
Result<LineRoles> line_roles(const BoardConfig& board, const map::MapView& map);

class ButtonPanel {
 public:
  ButtonPanel(const BoardConfig& board, LineRoles roles);

  // The edges up to now_ns: presses into `in`, the presence and talk lines' levels kept.
  void read(hal::InputLines& lines, std::int64_t now_ns, StateInputs& in);
  bool presence() const { return presence_; }
  bool talk_held() const { return talk_held_; }

 private:
  // The debounced changes confirmed by by_ns, into `in` and the kept levels.
  void take_confirmed(std::int64_t by_ns, StateInputs& in);

  LineRoles roles_;
  std::unique_ptr<input::Debouncer> debouncer_;
  std::array<hal::LineEvent, 64> raw_edges_{};
  std::array<hal::LineEvent, 16> clean_edges_{};
  bool presence_ = false;
  bool talk_held_ = false;
};

}  // namespace kiosk::firmware
