// The guide's behaviour over a visit, as a pure function of what happened this tick:
//
//   attract --someone present--> greet --greet_s--> select --choice--> explain --done--> farewell --> attract
//                                                     |  ^ heard "library"      |
//                                                     v  | back / "no" / timeout | a button or a new request:
//                                                   confirm --select / "yes"--> explain  back to select / confirm
//
// Speech proposes, the visitor decides: a request gives one to three candidates. One is
// confirmed ("Library? yes / no"); several are shown numbered ("1 Main Gate  2 Station"):
// the visitor picks one with up/down + select (a button press is their own choice: explained
// at once) or by saying its number (then confirmed once more by "yes" or select, since a
// number can be misheard too). "no" goes back to the list; "no, the library" (a new request)
// replaces the candidates, also while a route is being explained (barge-in). Nothing heard is
// ever explained without the visitor's yes or button.
//
// Interruptions: presence lost in greet/select/confirm/explain -> farewell (the route is
// dropped); nobody chooses for select_timeout_s -> farewell; a heard destination waits
// confirm_timeout_s for "select". After a farewell the guide only greets again once the
// presence has gone (or a button is pressed), so one visitor is not greeted twice. A passer-by
// seen in attract gets a welcoming gesture now and then (beckon).
// No hardware, no clock: the firmware feeds it inputs with the tick's time and carries out
// the actions. Allocates nothing after construction.
#pragma once

#include <cstdint>
#include <string_view>

namespace kiosk::firmware {

enum class SpokenAnswer : std::uint8_t { none, yes, no, pick };

inline constexpr int kMaxHeardCandidates = 3;

enum class GuideState : std::uint8_t { kAttract, kGreet, kSelect, kConfirm, kExplain, kFarewell };
std::string_view state_name(GuideState s);  // "attract", "greet", ...

struct StateTimings {
  double greet_s = 3.0;
  double select_timeout_s = 30.0;
  double confirm_timeout_s = 8.0;
  double farewell_s = 3.0;
  double beckon_cooldown_s = 20.0;
  // A spoken answer counts for what the screen shows only when it began at least this long
  // after it was shown: a visitor needs that to see it (a "yes" begun sooner was meant for
  // what was there before, e.g. while the guide's own voice was misheard as a new request).
  double answer_reaction_s = 0.8;
  // An answer heard while the guide's own voice was playing for more than this share of the
  // utterance may be the guide's words leaking through the echo canceller ("... please say
  // yes or no" heard as "yes"): it counts only with a confidence of at least
  // answer_over_playback_confidence.
  double answer_playback_share = 0.25;
  double answer_over_playback_confidence = 0.95;
  // A "yes" or a number lying (almost) wholly inside the guide's playback is its own words
  // ("Did you mean: one, ...") however confident: a visitor answers a question once it is
  // asked, so their answer runs past its end (the simulation's barged-in answers: 0.71-0.85;
  // the guide's echoed "one": 1.00, confidence 1.00). A "no" costs a turn at most: neither
  // playback rule gates it, except the confidence rule while a route is explained.
  double yes_inside_playback_share = 0.95;
};

struct StateInputs {
  double now_s = 0;
  bool present = false;    // someone stands at the board (debounced, with hysteresis)
  bool passer_by = false;  // someone is seen in the room but not at the board
  bool up = false, down = false, select = false, back = false;  // pressed this tick
  int destination_button = -1;                                  // a one-per-destination board: the destination pressed
  int heard_destination = -1;                                   // speech recognised a destination this tick
  // or several it may have been, best first (heard_destination is then ignored)
  int heard_candidates[kMaxHeardCandidates] = {-1, -1, -1};
  int heard_candidate_count = 0;
  SpokenAnswer heard_answer = SpokenAnswer::none;  // "yes", "no", a number (heard_pick, 0-based)
  int heard_pick = -1;
  // When the heard speech began (the tick's clock; < 0: unknown). An answer begun before the
  // screen showed what it would answer (StateTimings::answer_reaction_s) is not an answer to it.
  double heard_speech_start_s = -1;
  // The screen (GuideStateMachine::screen()) that was shown when that speech began; 0: unknown.
  // A "yes" or a number answers only the screen it was said to.
  std::uint32_t heard_screen = 0;
  float heard_confidence = 1.0f;      // the recognizer's, 0..1
  float heard_playback_share = 0.0f;  // share of the utterance the guide's voice was playing
  bool explanation_done = false;      // the planner has finished the route
};

struct StateActions {
  bool state_changed = false;
  std::string_view motion_state;  // the motion graph state to play ("idle", "greet", "listen", "farewell"); empty: keep
  int start_route_to = -1;        // start explaining the route to this destination
  bool stop_route = false;
};

class GuideStateMachine {
 public:
  GuideStateMachine(StateTimings timings, int destination_count);

  const StateActions& step(const StateInputs& in);

  GuideState state() const { return state_; }
  int highlighted() const { return highlighted_; }  // the destination list's cursor
  int confirming() const { return confirming_; }    // the heard destination awaiting "select", or -1
  // Several candidates on screen, awaiting a pick (confirming() is -1 meanwhile).
  bool choosing() const { return state_ == GuideState::kConfirm && candidate_count_ > 1; }
  int candidate_count() const { return candidate_count_; }
  int candidate(int i) const { return i >= 0 && i < candidate_count_ ? candidates_[i] : -1; }
  int candidate_cursor() const { return cursor_; }  // the candidate up/down has reached
  // What speech should listen for: answers (yes / no / a number / a destination again) while a
  // choice is on screen or a route is explained, requests otherwise.
  bool wants_answer() const { return state_ == GuideState::kConfirm || state_ == GuideState::kExplain; }
  int destination() const { return destination_; }  // the destination being explained, or -1
  bool wants_speech() const;                        // the states in which a request makes sense
  double entered_s() const { return entered_s_; }
  // Which question is on screen: changes whenever what an answer would answer changes (new
  // candidates, a pick to confirm, the list, an explanation). Never 0.
  std::uint32_t screen() const { return screen_; }

 private:
  void enter(GuideState s, double now_s);
  void step_attract(const StateInputs& in);
  void step_greet(const StateInputs& in);
  void step_select(const StateInputs& in);
  void step_confirm(const StateInputs& in);
  void step_explain(const StateInputs& in);
  void step_farewell(const StateInputs& in);
  bool any_button(const StateInputs& in) const;
  void move_highlight(const StateInputs& in);
  void explain(int destination, double now_s);
  int heard_count(const StateInputs& in) const;
  void propose(const StateInputs& in);
  void step_choosing(const StateInputs& in);
  void back_to_select(const StateInputs& in);
  void new_screen();
  SpokenAnswer answer_to_screen(const StateInputs& in) const;
  bool over_playback(const StateInputs& in) const;  // heard over the guide's voice, not confidently

  StateTimings timings_;
  int destination_count_;
  GuideState state_ = GuideState::kAttract;
  StateActions actions_;
  double entered_s_ = 0;
  double last_input_s_ = 0;
  double last_beckon_s_ = -1e9;
  bool awaiting_absence_ = false;
  bool beckoning_ = false;
  int highlighted_ = 0;
  int confirming_ = -1;
  int destination_ = -1;
  int candidates_[kMaxHeardCandidates] = {-1, -1, -1};
  int candidate_count_ = 0;
  int cursor_ = 0;
  double shown_s_ = 0;  // when the candidates on screen were shown
  std::uint32_t screen_ = 1;
};

}  // namespace kiosk::firmware
