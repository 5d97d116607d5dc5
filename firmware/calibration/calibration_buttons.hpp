// The board's up / down / select / back lines as the calibration reads them: raw edges through
// the debouncer (runtime/input, as the guide's ButtonPanel does) into CalibrationEdges that
// keep each change's own time (the session's held steps count from it), plus the raw and the
// debounced level of any line (the boot check of the enter buttons). Buffers fixed at
// construction.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "firmware/board/board_config.hpp"
#include "firmware/calibration/calibration_session.hpp"
#include "hal/input_lines.hpp"
#include "input/debouncer.hpp"

namespace kiosk::firmware {

class CalibrationButtons {
 public:
  explicit CalibrationButtons(const BoardConfig& board);

  // The debounced changes of the four buttons confirmed by now_ns, oldest first (the span
  // stays valid until the next read).
  std::span<const CalibrationEdge> read(hal::InputLines& lines, std::int64_t now_ns);
  bool raw_active(int line) const { return line >= 0 && line < static_cast<int>(raw_.size()) && raw_[line]; }
  bool stable_active(int line) const { return line >= 0 && debouncer_->stable_level(static_cast<std::uint16_t>(line)); }

 private:
  void take_confirmed(std::int64_t by_ns);

  std::array<int, 4> line_of_button_{};  // by CalibrationButton, -1: the board has none
  std::unique_ptr<input::Debouncer> debouncer_;
  std::vector<char> raw_;
  std::array<hal::LineEvent, 64> raw_edges_{};
  std::array<hal::LineEvent, 16> clean_edges_{};
  std::array<CalibrationEdge, 64> out_{};
  std::size_t out_count_ = 0;
};

}  // namespace kiosk::firmware
