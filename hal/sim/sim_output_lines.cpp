#include "hal/sim/sim_output_lines.hpp"

namespace kiosk::hal::sim {

SimOutputLines::SimOutputLines(std::span<const std::string> line_names, std::size_t capacity)
    : names_(line_names.begin(), line_names.end()), levels_(line_names.size(), 0) {
  changes_.reserve(capacity);
}

Status SimOutputLines::set(std::size_t line, bool on, std::int64_t now_ns) {
  if (line >= levels_.size()) return make_error("sim output lines: no line " + std::to_string(line));
  if (static_cast<bool>(levels_[line]) == on) return {};
  levels_[line] = on;
  if (changes_.size() < changes_.capacity()) changes_.push_back({now_ns, static_cast<std::uint16_t>(line), on});
  else ++dropped_;
  return {};
}

std::int64_t SimOutputLines::on_time_ns(std::size_t line, std::int64_t now_ns) const {
  std::int64_t total = 0, since = -1;
  for (const OutputChange& c : changes_) {
    if (c.line != line) continue;
    if (c.on && since < 0) since = c.at_ns;
    if (!c.on && since >= 0) total += c.at_ns - since, since = -1;
  }
  if (since >= 0 && now_ns > since) total += now_ns - since;
  return total;
}

}  // namespace kiosk::hal::sim
