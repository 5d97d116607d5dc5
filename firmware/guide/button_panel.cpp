#include "firmware/guide/button_panel.hpp"

#include <string>

namespace kiosk::firmware {
namespace {

std::vector<std::int64_t> debounce_times_ns(const BoardConfig& board) {
  std::vector<std::int64_t> ns;
  for (const InputLineConfig& l : board.lines) ns.push_back(static_cast<std::int64_t>(l.debounce_ms * 1e6));
  return ns;
}

int destination_named(const map::MapView& map, std::string_view id) {
  for (std::uint32_t d = 0; d < map.destinations().size(); ++d)
    if (map.text(map.destinations()[d].id) == id) return static_cast<int>(d);
  return -1;
}

}  // namespace

Result<LineRoles> line_roles(const BoardConfig& board, const map::MapView& map) {
  LineRoles r;
  r.up = board.line_index("up"), r.down = board.line_index("down");
  r.select = board.line_index("select"), r.back = board.line_index("back");
  r.talk = board.line_index("talk"), r.presence = board.line_index("presence");
  for (const InputLineConfig& line : board.lines) {
    const bool dest_line = line.name.rfind("dest:", 0) == 0;
    const int dest = dest_line ? destination_named(map, std::string_view(line.name).substr(5)) : -1;
    if (dest_line && dest < 0)
      return make_error(board.source.string() + ": input line \"" + line.name + "\": no such destination in the map");
    r.destination_of_line.push_back(dest);
  }
  const bool list_buttons = r.select >= 0 && (r.up >= 0 || r.down >= 0);
  bool dest_buttons = false;
  for (int d : r.destination_of_line) dest_buttons = dest_buttons || d >= 0;
  if (!list_buttons && !dest_buttons)
    return make_error(board.source.string() +
                      ": input lines: a visitor could not choose anything (give up/down/select or dest:<id> lines)");
  return r;
}

ButtonPanel::ButtonPanel(const BoardConfig& board, LineRoles roles)
    : roles_(std::move(roles)), debouncer_(std::make_unique<input::Debouncer>(debounce_times_ns(board))) {}

// Each raw edge goes to the debouncer only after the debouncer was asked what was confirmed by
// that edge's time: a level that lasted the debounce time before the next edge is a change
// even when both edges come in one read. The debouncer keeps only the newest raw level, so a
// late tick (an overrun: 200 ms apart on a loaded machine) handed a whole press, down and up
// again, would otherwise see the line back where it was and lose the press.
void ButtonPanel::read(hal::InputLines& lines, std::int64_t now_ns, StateInputs& in) {
  auto raw = lines.poll(now_ns, raw_edges_);
  if (raw)
    for (std::size_t i = 0; i < *raw; ++i) {
      take_confirmed(raw_edges_[i].timestamp_ns, in);
      debouncer_->push(raw_edges_[i]);
    }
  take_confirmed(now_ns, in);
}

void ButtonPanel::take_confirmed(std::int64_t by_ns, StateInputs& in) {
  const std::size_t n = debouncer_->poll(by_ns, clean_edges_);
  const LineRoles& r = roles_;
  for (std::size_t i = 0; i < n; ++i) {
    const hal::LineEvent& e = clean_edges_[i];
    const int line = e.line;
    if (line == r.presence) presence_ = e.active;
    if (line == r.talk) talk_held_ = e.active;
    if (!e.active) continue;  // buttons act when pressed
    in.up |= line == r.up, in.down |= line == r.down;
    in.select |= line == r.select, in.back |= line == r.back;
    if (line < static_cast<int>(r.destination_of_line.size()) && r.destination_of_line[line] >= 0)
      in.destination_button = r.destination_of_line[line];
  }
}

}  // namespace kiosk::firmware
