// hal::InputLines: the board's digital inputs (buttons and the presence sensor) as raw,
// timestamped edges, exactly as the line reports them, chatter included. The board config
// names the lines ("up", "down", "select", "back", "talk", "presence", or one per destination
// "dest:library"); a backend reports each line by its index in that list. Debouncing is done
// above the backend (runtime/input), so every backend gets the same, tested behaviour.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/result.hpp"
#include "input/line_event.hpp"

namespace kiosk::hal {

using LineEvent = input::LineEvent;

class InputLines {
 public:
  virtual ~InputLines() = default;
  // The lines, in index order, by name (from the board config).
  virtual std::span<const std::string> names() const = 0;
  // Moves the edges that happened up to now_ns into `out`, oldest first, without blocking and
  // without allocating; returns how many. Edges that do not fit stay for the next call.
  virtual Result<std::size_t> poll(std::int64_t now_ns, std::span<LineEvent> out) = 0;
};

}  // namespace kiosk::hal
