#include "firmware/calibration/calibration_buttons.hpp"

#include <utility>

namespace kiosk::firmware {
namespace {

std::vector<std::int64_t> debounce_times_ns(const BoardConfig& board) {
  std::vector<std::int64_t> ns;
  for (const InputLineConfig& l : board.lines) ns.push_back(static_cast<std::int64_t>(l.debounce_ms * 1e6));
  return ns;
}

}  // namespace

CalibrationButtons::CalibrationButtons(const BoardConfig& board)
    : debouncer_(std::make_unique<input::Debouncer>(debounce_times_ns(board))), raw_(board.lines.size(), 0) {
  line_of_button_ = {board.line_index("up"), board.line_index("down"), board.line_index("select"),
                     board.line_index("back")};
}

// As ButtonPanel::read: each raw edge goes to the debouncer only after what was confirmed by
// its time was taken, so that a whole press inside one late read is not lost.
std::span<const CalibrationEdge> CalibrationButtons::read(hal::InputLines& lines, std::int64_t now_ns) {
  out_count_ = 0;
  auto raw = lines.poll(now_ns, raw_edges_);
  if (raw)
    for (std::size_t i = 0; i < *raw; ++i) {
      const hal::LineEvent& e = raw_edges_[i];
      take_confirmed(e.timestamp_ns);
      debouncer_->push(e);
      if (e.line < raw_.size()) raw_[e.line] = e.active;
    }
  take_confirmed(now_ns);
  // The debouncer confirms line by line: put the changes of one read in time order (an
  // insertion sort, stable and without allocation).
  for (std::size_t i = 1; i < out_count_; ++i)
    for (std::size_t j = i; j > 0 && out_[j].at_ns < out_[j - 1].at_ns; --j) std::swap(out_[j], out_[j - 1]);
  return {out_.data(), out_count_};
}

void CalibrationButtons::take_confirmed(std::int64_t by_ns) {
  const std::size_t n = debouncer_->poll(by_ns, clean_edges_);
  for (std::size_t i = 0; i < n; ++i) {
    const hal::LineEvent& e = clean_edges_[i];
    for (int b = 0; b < 4; ++b)
      if (line_of_button_[b] == e.line && out_count_ < out_.size())
        out_[out_count_++] = {static_cast<CalibrationButton>(b), e.active, e.timestamp_ns};
  }
}

}  // namespace kiosk::firmware
