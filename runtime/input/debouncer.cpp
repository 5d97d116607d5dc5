#include "input/debouncer.hpp"

namespace kiosk::input {

Debouncer::Debouncer(std::span<const std::int64_t> debounce_ns_per_line) {
  lines_.resize(debounce_ns_per_line.size());
  for (std::size_t i = 0; i < lines_.size(); ++i) lines_[i].debounce_ns = debounce_ns_per_line[i];
}

void Debouncer::push(const LineEvent& raw) {
  if (raw.line >= lines_.size()) return;
  LineState& s = lines_[raw.line];
  if (raw.active == s.raw) return;  // a repeated level is no edge
  s.raw = raw.active;
  s.raw_since_ns = raw.timestamp_ns;
}

std::size_t Debouncer::poll(std::int64_t now_ns, std::span<LineEvent> out) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < lines_.size() && n < out.size(); ++i) {
    LineState& s = lines_[i];
    if (s.raw == s.stable || now_ns - s.raw_since_ns < s.debounce_ns) continue;
    s.stable = s.raw;
    out[n++] = {s.raw_since_ns, static_cast<std::uint16_t>(i), s.stable};
  }
  return n;
}

}  // namespace kiosk::input
