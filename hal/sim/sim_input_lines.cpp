#include "hal/sim/sim_input_lines.hpp"

#include <algorithm>
#include <cmath>

namespace kiosk::hal::sim {
namespace {

std::int64_t to_ns(double t_s) { return static_cast<std::int64_t>(std::llround(t_s * 1e9)); }

Result<std::uint16_t> line_index(const Scenario& s, std::span<const std::string> names, const std::string& line,
                                 const char* what, int source_line) {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == line) return static_cast<std::uint16_t>(i);
  std::string known;
  for (const std::string& n : names) known += (known.empty() ? "" : ", ") + n;
  return make_error(s.source_name + ":" + std::to_string(source_line) + ": " + what + ".line: unknown line \"" + line +
                    "\" (the board has: " + known + ")");
}

// A real line reports changes only: drop edges that leave a line as it was (overlapping
// presses, a level set twice).
void keep_changes_only(std::vector<LineEvent>& edges, std::size_t line_count) {
  std::vector<bool> state(line_count, false);
  std::size_t kept = 0;
  for (const LineEvent& e : edges) {
    if (state[e.line] == e.active) continue;
    state[e.line] = e.active;
    edges[kept++] = e;
  }
  edges.resize(kept);
}

}  // namespace

void append_edges(double at_s, std::uint16_t line, bool active, int chatter, double chatter_ms,
                  std::vector<LineEvent>& out) {
  const std::int64_t start_ns = to_ns(at_s);
  out.push_back({start_ns, line, active});
  for (int k = 1; k <= chatter; ++k) {
    out.push_back({start_ns + to_ns((2 * k - 1) * chatter_ms * 1e-3), line, !active});
    out.push_back({start_ns + to_ns(2 * k * chatter_ms * 1e-3), line, active});
  }
}

Result<std::unique_ptr<SimInputLines>> SimInputLines::create(const Scenario& scenario,
                                                             std::span<const std::string> line_names) {
  auto lines = std::make_unique<SimInputLines>();
  lines->names_.assign(line_names.begin(), line_names.end());
  std::vector<LineEvent>& edges = lines->edges_;
  for (const LinePress& p : scenario.presses) {
    auto index = line_index(scenario, line_names, p.line, "press", p.source_line);
    if (!index) return index.error();
    append_edges(p.at_s, *index, true, p.chatter, p.chatter_ms, edges);
    append_edges(p.at_s + p.hold_s, *index, false, p.chatter, p.chatter_ms, edges);
  }
  for (const LineLevel& l : scenario.levels) {
    auto index = line_index(scenario, line_names, l.line, "level", l.source_line);
    if (!index) return index.error();
    append_edges(l.at_s, *index, l.active, l.chatter, l.chatter_ms, edges);
  }
  std::stable_sort(edges.begin(), edges.end(),
                   [](const LineEvent& a, const LineEvent& b) { return a.timestamp_ns < b.timestamp_ns; });
  keep_changes_only(edges, line_names.size());
  return lines;
}

Result<std::size_t> SimInputLines::poll(std::int64_t now_ns, std::span<LineEvent> out) {
  std::size_t n = 0;
  while (n < out.size() && next_ < edges_.size() && edges_[next_].timestamp_ns <= now_ns) out[n++] = edges_[next_++];
  return n;
}

}  // namespace kiosk::hal::sim
