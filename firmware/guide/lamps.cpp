#include "firmware/guide/lamps.hpp"

#include <algorithm>

namespace kiosk::firmware {

bool button_acts(GuideState state, bool speech_wanted, int line, const LineRoles& r) {
  if (line < 0) return false;
  const bool destination = line < static_cast<int>(r.destination_of_line.size()) &&
                           r.destination_of_line[static_cast<std::size_t>(line)] >= 0;
  switch (state) {
    case GuideState::kSelect:
    case GuideState::kConfirm:
      return line == r.up || line == r.down || line == r.select || line == r.back || destination ||
             (line == r.talk && speech_wanted);
    case GuideState::kExplain:
      return line == r.back || destination;
    default:
      return false;
  }
}

Lamps::Lamps(const BoardConfig& board, const LineRoles& roles) : roles_(roles) {
  for (const OutputLineConfig& o : board.outputs)
    input_line_of_.push_back(o.name == "listening" ? kListening : board.line_index(o.name.substr(10)));
  use_.resize(input_line_of_.size());
  on_since_ns_.assign(input_line_of_.size(), -1);
}

void Lamps::carry_over(const Lamps& old) {
  if (old.use_.size() != use_.size()) return;
  std::copy(old.use_.begin(), old.use_.end(), use_.begin());
  std::copy(old.on_since_ns_.begin(), old.on_since_ns_.end(), on_since_ns_.begin());
}

LampUse Lamps::use(std::size_t output, std::int64_t now_ns) const {
  LampUse u = use_.at(output);
  if (on_since_ns_[output] >= 0) u.on_ns += now_ns - on_since_ns_[output];
  return u;
}

Status Lamps::update(hal::OutputLines& outputs, GuideState state, bool speech_wanted, bool listening,
                     std::int64_t now_ns) {
  Status first;
  for (std::size_t i = 0; i < input_line_of_.size(); ++i) {
    const int line = input_line_of_[i];
    const bool on = line == kListening ? listening : button_acts(state, speech_wanted, line, roles_);
    if (on != (on_since_ns_[i] >= 0)) {
      if (on) ++use_[i].switched_on, on_since_ns_[i] = now_ns;
      else use_[i].on_ns += now_ns - on_since_ns_[i], on_since_ns_[i] = -1;
    }
    Status s = outputs.set(i, on, now_ns);
    if (!s && first.ok()) first = std::move(s);
  }
  return first;
}

}  // namespace kiosk::firmware
