// Software debouncing of the board's input lines (libgpiod 1.6 in Debian has no kernel
// debounce). A line's level counts as changed once the raw level has stayed the same for the
// line's debounce time; the bounces of a chattering contact inside that time vanish. Pure
// logic on timestamps, so tests drive it with synthetic edges.
//
//   Debouncer d({20ms, 20ms, 200ms});       // one time per line, allocates here only
//   d.push(raw_edge) ...;                   // raw edges in time order
//   n = d.poll(now_ns, out);                // the stable changes confirmed by now_ns
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "input/line_event.hpp"

namespace kiosk::input {

class Debouncer {
 public:
  explicit Debouncer(std::span<const std::int64_t> debounce_ns_per_line);

  // A raw edge; edges of one line must come in time order. Unknown lines are ignored.
  void push(const LineEvent& raw);
  // Writes the stable changes confirmed by now_ns (a change is confirmed debounce time after
  // the last raw edge of a burst); each carries the time that edge happened. Returns how many.
  std::size_t poll(std::int64_t now_ns, std::span<LineEvent> out);
  bool stable_level(std::uint16_t line) const { return line < lines_.size() && lines_[line].stable; }
  std::size_t line_count() const { return lines_.size(); }

 private:
  struct LineState {
    std::int64_t debounce_ns = 0;
    bool stable = false;
    bool raw = false;
    std::int64_t raw_since_ns = 0;
  };
  std::vector<LineState> lines_;
};

}  // namespace kiosk::input
