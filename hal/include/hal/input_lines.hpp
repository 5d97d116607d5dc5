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

namespace kiosk::hal {

struct LineEvent {
  std::int64_t timestamp_ns = 0;  // CLOCK_MONOTONIC (or the sim clock)
  std::uint16_t line = 0;         // index into the board's line list
  bool active = false;            // true: pressed / someone present (active level applied)
};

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
