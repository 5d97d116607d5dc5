#include "firmware/guide/guide_state_machine.hpp"

namespace kiosk::firmware {

std::string_view state_name(GuideState s) {
  switch (s) {
    case GuideState::kAttract:
      return "attract";
    case GuideState::kGreet:
      return "greet";
    case GuideState::kSelect:
      return "select";
    case GuideState::kConfirm:
      return "confirm";
    case GuideState::kExplain:
      return "explain";
    case GuideState::kFarewell:
      return "farewell";
  }
  return "?";
}

GuideStateMachine::GuideStateMachine(StateTimings timings, int destination_count)
    : timings_(timings), destination_count_(destination_count) {}

bool GuideStateMachine::wants_speech() const {
  return state_ == GuideState::kSelect || state_ == GuideState::kConfirm || state_ == GuideState::kExplain;
}

bool GuideStateMachine::any_button(const StateInputs& in) const {
  return in.up || in.down || in.select || in.back || in.destination_button >= 0;
}

void GuideStateMachine::new_screen() {
  if (++screen_ == 0) screen_ = 1;  // 0 means "unknown" in StateInputs
}

void GuideStateMachine::enter(GuideState s, double now_s) {
  state_ = s;
  new_screen();
  beckoning_ = false;
  entered_s_ = now_s;
  last_input_s_ = now_s;
  actions_.state_changed = true;
  switch (s) {
    case GuideState::kAttract:
      actions_.motion_state = "idle";
      break;
    case GuideState::kGreet:
      actions_.motion_state = "greet";
      break;
    case GuideState::kSelect:
    case GuideState::kConfirm:
      actions_.motion_state = "listen";
      break;
    case GuideState::kExplain:
      actions_.motion_state = {};
      break;  // the route plays
    case GuideState::kFarewell:
      actions_.motion_state = "farewell";
      break;
  }
}

// The candidates heard this tick that are destinations of this map.
int GuideStateMachine::heard_count(const StateInputs& in) const {
  int n = 0;
  if (in.heard_candidate_count > 0) {
    for (int i = 0; i < in.heard_candidate_count && i < kMaxHeardCandidates; ++i)
      n += in.heard_candidates[i] >= 0 && in.heard_candidates[i] < destination_count_;
    return n;
  }
  return in.heard_destination >= 0 && in.heard_destination < destination_count_ ? 1 : 0;
}

// What was heard goes on screen for the visitor to confirm (one) or pick from (several).
void GuideStateMachine::propose(const StateInputs& in) {
  candidate_count_ = 0;
  if (in.heard_candidate_count > 0) {
    for (int i = 0; i < in.heard_candidate_count && i < kMaxHeardCandidates; ++i)
      if (in.heard_candidates[i] >= 0 && in.heard_candidates[i] < destination_count_)
        candidates_[candidate_count_++] = in.heard_candidates[i];
  } else {
    candidates_[candidate_count_++] = in.heard_destination;
  }
  cursor_ = 0;
  confirming_ = candidate_count_ == 1 ? candidates_[0] : -1;
  highlighted_ = candidates_[0];
  shown_s_ = in.now_s;
  enter(GuideState::kConfirm, in.now_s);  // (again: a new request restarts the wait)
}

// The answer heard, if it answers what is on screen now: said to this screen (when the worker
// knows which), begun after the visitor could have seen it, and not the guide's own voice
// leaking through the echo canceller (while it played, only a confident answer counts).
bool GuideStateMachine::over_playback(const StateInputs& in) const {
  return in.heard_playback_share > timings_.answer_playback_share &&
         in.heard_confidence < timings_.answer_over_playback_confidence;
}

SpokenAnswer GuideStateMachine::answer_to_screen(const StateInputs& in) const {
  if (in.heard_screen != 0 && in.heard_screen != screen_) return SpokenAnswer::none;
  if (in.heard_speech_start_s >= 0 && in.heard_speech_start_s < shown_s_ + timings_.answer_reaction_s)
    return SpokenAnswer::none;
  // A "no" costs a turn at most: only a yes or a number is held to the guide's voice here.
  const bool agrees = in.heard_answer == SpokenAnswer::yes || in.heard_answer == SpokenAnswer::pick;
  if (agrees && (over_playback(in) || in.heard_playback_share >= timings_.yes_inside_playback_share))
    return SpokenAnswer::none;
  return in.heard_answer;
}

void GuideStateMachine::back_to_select(const StateInputs& in) {
  confirming_ = -1;
  candidate_count_ = 0;
  enter(GuideState::kSelect, in.now_s);
}

void GuideStateMachine::explain(int destination, double now_s) {
  if (destination < 0 || destination >= destination_count_) return;
  destination_ = destination;
  confirming_ = -1;
  candidate_count_ = 0;
  highlighted_ = destination;
  enter(GuideState::kExplain, now_s);
  actions_.start_route_to = destination;
}

const StateActions& GuideStateMachine::step(const StateInputs& in) {
  actions_ = {};
  if (!in.present) awaiting_absence_ = false;
  switch (state_) {
    case GuideState::kAttract:
      step_attract(in);
      break;
    case GuideState::kGreet:
      step_greet(in);
      break;
    case GuideState::kSelect:
      step_select(in);
      break;
    case GuideState::kConfirm:
      step_confirm(in);
      break;
    case GuideState::kExplain:
      step_explain(in);
      break;
    case GuideState::kFarewell:
      step_farewell(in);
      break;
  }
  return actions_;
}

void GuideStateMachine::step_attract(const StateInputs& in) {
  if (any_button(in)) {  // someone went straight for the buttons
    enter(GuideState::kSelect, in.now_s);
    if (in.destination_button >= 0) explain(in.destination_button, in.now_s);
    return;
  }
  if (in.present && !awaiting_absence_) return enter(GuideState::kGreet, in.now_s);
  if (in.passer_by && in.now_s - last_beckon_s_ > timings_.beckon_cooldown_s) {
    last_beckon_s_ = in.now_s;
    beckoning_ = true;
    actions_.motion_state = "greet";  // a welcoming gesture; the guide stays in attract
  } else if (beckoning_ && in.now_s - last_beckon_s_ > timings_.greet_s) {
    beckoning_ = false;
    actions_.motion_state = "idle";
  }
}

void GuideStateMachine::step_greet(const StateInputs& in) {
  if (!in.present) return enter(GuideState::kAttract, in.now_s);
  if (any_button(in) || heard_count(in) > 0 || in.now_s - entered_s_ >= timings_.greet_s) {
    highlighted_ = 0;  // a new visitor starts at the top of the list
    enter(GuideState::kSelect, in.now_s);
    step_select(in);  // the press or the request that ended the greeting counts
  }
}

void GuideStateMachine::move_highlight(const StateInputs& in) {
  if (destination_count_ <= 0) return;
  if (in.down) highlighted_ = (highlighted_ + 1) % destination_count_;
  if (in.up) highlighted_ = (highlighted_ + destination_count_ - 1) % destination_count_;
}

void GuideStateMachine::step_select(const StateInputs& in) {
  if (!in.present && !any_button(in)) return enter(GuideState::kFarewell, in.now_s);
  if (any_button(in) || heard_count(in) > 0) last_input_s_ = in.now_s;
  if (in.destination_button >= 0) return explain(in.destination_button, in.now_s);
  if (heard_count(in) > 0) return propose(in);
  move_highlight(in);
  if (in.select) return explain(highlighted_, in.now_s);
  if (in.now_s - last_input_s_ >= timings_.select_timeout_s) enter(GuideState::kFarewell, in.now_s);
}

void GuideStateMachine::step_confirm(const StateInputs& in) {
  if (!in.present && !any_button(in)) return enter(GuideState::kFarewell, in.now_s);
  if (heard_count(in) > 0) return propose(in);  // a new request ("no, the library")
  if (candidate_count_ > 1) return step_choosing(in);
  const SpokenAnswer said = answer_to_screen(in);
  if (in.select || said == SpokenAnswer::yes) return explain(confirming_, in.now_s);
  if (in.back || in.up || in.down || in.destination_button >= 0 || said == SpokenAnswer::no ||
      in.now_s - entered_s_ >= timings_.confirm_timeout_s) {
    back_to_select(in);
    if (in.destination_button >= 0 || in.up || in.down) step_select(in);
  }
}

// Several candidates on screen: up/down + select (explained at once: the visitor's own
// press), a number said (confirmed once more), "no" / back / the timeout: the list again.
void GuideStateMachine::step_choosing(const StateInputs& in) {
  if (in.destination_button >= 0) return explain(in.destination_button, in.now_s);
  if (in.select) return explain(candidates_[cursor_], in.now_s);
  const SpokenAnswer said = answer_to_screen(in);
  if (said == SpokenAnswer::pick && in.heard_pick >= 0 && in.heard_pick < candidate_count_) {
    confirming_ = highlighted_ = candidates_[in.heard_pick];
    candidates_[0] = confirming_;
    candidate_count_ = 1;
    cursor_ = 0;
    entered_s_ = shown_s_ = in.now_s;
    new_screen();  // "yes" now confirms this pick
    return;
  }
  if (in.back || said == SpokenAnswer::no || in.now_s - entered_s_ >= timings_.confirm_timeout_s)
    return back_to_select(in);
  if (in.down) cursor_ = (cursor_ + 1) % candidate_count_;
  if (in.up) cursor_ = (cursor_ + candidate_count_ - 1) % candidate_count_;
  if (in.up || in.down) {
    highlighted_ = candidates_[cursor_];
    entered_s_ = in.now_s;  // the visitor is choosing
  }
}

void GuideStateMachine::step_explain(const StateInputs& in) {
  if (!in.present && !any_button(in)) {
    actions_.stop_route = true;
    return enter(GuideState::kFarewell, in.now_s);
  }
  if (in.explanation_done) return enter(GuideState::kFarewell, in.now_s);
  // A new choice interrupts; a plain "no" too, unless it may be the explanation's own echo.
  if (any_button(in) || heard_count(in) > 0 || (answer_to_screen(in) == SpokenAnswer::no && !over_playback(in))) {
    actions_.stop_route = true;
    destination_ = -1;
    enter(GuideState::kSelect, in.now_s);
    StateInputs again = in;
    again.select = false;  // "select" during an explanation reopens the list, it does not re-pick
    step_select(again);
    actions_.stop_route = true;
  }
}

void GuideStateMachine::step_farewell(const StateInputs& in) {
  if (in.now_s - entered_s_ < timings_.farewell_s) return;
  destination_ = -1;
  awaiting_absence_ = in.present;
  enter(GuideState::kAttract, in.now_s);
}

}  // namespace kiosk::firmware
