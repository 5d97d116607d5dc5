// The guide's behaviour over a visit, as a pure function of what happened this tick:
//
//   attract --someone present--> greet --greet_s--> select --choice--> explain --done--> farewell --> attract
//                                                     |  ^ heard "library"      |
//                                                     v  | back / timeout       | a button or a new request:
//                                                   confirm --select--> explain  back to select / confirm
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

enum class GuideState : std::uint8_t { kAttract, kGreet, kSelect, kConfirm, kExplain, kFarewell };
std::string_view state_name(GuideState s);  // "attract", "greet", ...

struct StateTimings {
  double greet_s = 3.0;
  double select_timeout_s = 30.0;
  double confirm_timeout_s = 8.0;
  double farewell_s = 3.0;
  double beckon_cooldown_s = 20.0;
};

struct StateInputs {
  double now_s = 0;
  bool present = false;    // someone stands at the board (debounced, with hysteresis)
  bool passer_by = false;  // someone is seen in the room but not at the board
  bool up = false, down = false, select = false, back = false;  // pressed this tick
  int destination_button = -1;                                  // a one-per-destination board: the destination pressed
  int heard_destination = -1;                                   // speech recognised a destination this tick
  bool explanation_done = false;                                // the planner has finished the route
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
  int destination() const { return destination_; }  // the destination being explained, or -1
  bool wants_speech() const;                        // the states in which a request makes sense
  double entered_s() const { return entered_s_; }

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
};

}  // namespace kiosk::firmware
