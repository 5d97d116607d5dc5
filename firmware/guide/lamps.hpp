// The board's lamps as the guide state asks for them (hal::OutputLines): "listening" is lit
// while the recogniser listens; "backlight:<line>" is lit while pressing that button does
// something: up / down / select / back and the destination buttons while choosing, "back" and
// the destination buttons during an explanation (a new choice), "talk" while a spoken request
// makes sense. Pure policy (lamp_levels) plus a small driver that writes only changes.
#pragma once

#include <cstdint>
#include <vector>

#include "firmware/board/board_config.hpp"
#include "firmware/guide/button_panel.hpp"
#include "firmware/guide/guide_state_machine.hpp"
#include "hal/output_lines.hpp"

namespace kiosk::firmware {

// Whether the button on input line `line` does something in `state`.
bool button_acts(GuideState state, bool speech_wanted, int line, const LineRoles& roles);

// What one lamp did over a run (for the report).
struct LampUse {
  std::uint32_t switched_on = 0;
  std::int64_t on_ns = 0;
};

class Lamps {
 public:
  Lamps(const BoardConfig& board, const LineRoles& roles);
  // Drives every lamp for this tick; the first failure (a lost chip) is returned, the others
  // keep being driven. No allocation.
  Status update(hal::OutputLines& outputs, GuideState state, bool speech_wanted, bool listening, std::int64_t now_ns);
  // A hot swap: the lamps' history so far comes from the Guide being replaced (same board, so
  // the same outputs: copies into storage of the same size, no allocation).
  void carry_over(const Lamps& old);
  // Per output line, up to now_ns.
  LampUse use(std::size_t output, std::int64_t now_ns) const;

 private:
  static constexpr int kListening = -1;
  LineRoles roles_;
  std::vector<int> input_line_of_;  // per output: the input line it backlights, or kListening
  std::vector<LampUse> use_;
  std::vector<std::int64_t> on_since_ns_;  // -1: off
};

}  // namespace kiosk::firmware
