// What the speech worker heard, as the state machine's inputs for this tick: the candidates
// of a request, an answer to the screen, and when the speech began (on the tick's clock,
// whose zero is clock_origin_ns; the worker's stream time is the same monotonic clock).
#pragma once

#include <cstdint>

#include "firmware/guide/guide_state_machine.hpp"
#include "firmware/workers/speech_worker.hpp"

namespace kiosk::firmware {

inline SpokenAnswer spoken_answer(speech::AnswerKind k) {
  switch (k) {
    case speech::AnswerKind::yes:
      return SpokenAnswer::yes;
    case speech::AnswerKind::no:
      return SpokenAnswer::no;
    case speech::AnswerKind::pick:
      return SpokenAnswer::pick;
    case speech::AnswerKind::none:
      break;
  }
  return SpokenAnswer::none;
}

inline void take_speech(const SpeechEvent& e, std::int64_t clock_origin_ns, StateInputs& in) {
  in.heard_candidate_count = 0;
  for (int i = 0; i < e.candidate_count && i < kMaxHeardCandidates; ++i)
    in.heard_candidates[in.heard_candidate_count++] = e.candidates[i];
  in.heard_destination = in.heard_candidate_count > 0 ? in.heard_candidates[0] : -1;
  in.heard_answer = spoken_answer(e.answer);
  in.heard_pick = e.pick;
  in.heard_screen = e.screen;
  in.heard_confidence = e.confidence;
  in.heard_playback_share = e.playback_share;
  in.heard_speech_start_s = e.speech_start_ns > 0 ? double(e.speech_start_ns - clock_origin_ns) * 1e-9 : -1.0;
}

}  // namespace kiosk::firmware
