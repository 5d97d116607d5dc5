// Task success: simulated visitors ask the guide for a destination by voice and answer the
// screen as a person would, through the real recognizer, echo canceller and state machine.
//
// A visitor (an espeak-ng voice at a speed, with a room's noise) says a request in one of
// their carrier phrases. The guide's state machine (firmware/guide) shows one candidate
// ("Library? yes / no") or several, numbered; the guide reads them out, and the visitor starts
// answering before the guide has finished (its voice reaches the microphone through a
// delayed, filtered echo path and is cancelled with the playback as reference). The visitor:
// says yes to the right destination and no (half of them "no, the <name>": a correction
// that is a new request) to a wrong one; picks the right candidate's number when it is shown
// (then confirms it), says "no" when it is not; rephrases the request once it was rejected
// or refused. A turn is an utterance that names the destination; answers are not turns.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "audio/echo_canceller.hpp"
#include "core/result.hpp"
#include "speech/recognizer.hpp"

namespace kiosk::speech::sim {

struct Visitor {
  std::string voice;  // espeak-ng voice ("en-gb-scotland")
  int rate_wpm = 160;
  double noise_rms = 300;  // room noise in the microphone (16-bit samples)
  int style = 0;           // picks carriers and the wording of answers (deterministic)
};

struct SimConfig {
  bool echo = true;         // the guide's voice reaches the microphone
  bool cancel_echo = true;  // ... and is cancelled (the reference is the playback)
  double echo_gain = 0.5;   // the echo path's loudest tap
  double barge_in_s = 0.6;  // the visitor starts answering this long before the guide ends
  int max_turns = 3;        // requests a visitor makes before giving up
  int max_utterances = 8;   // of all kinds
  std::string guide_voice = "en-us";
};

struct VisitOutcome {
  std::int32_t target = -1;
  std::int32_t explained = -1;   // what the guide started explaining, -1: nothing
  int turns = 0;                 // requests (utterances naming the destination)
  int utterances = 0;            // requests and answers
  double seconds = 0;            // from the first word to the explanation starting
  std::vector<std::string> log;  // what was said and what the screen showed
  bool right() const { return explained == target; }
  bool wrong() const { return explained >= 0 && explained != target; }
};

struct TaskScore {
  int visits = 0, right_within_2 = 0, right = 0, wrong = 0;
  double turns_sum = 0, seconds_sum = 0, utterances_sum = 0;
  double audio_s = 0, recognizer_cpu_s = 0, canceller_cpu_s = 0;
  std::vector<double> latency_ms;  // end of speech -> result, every utterance
  double success_within_2() const { return visits ? double(right_within_2) / visits : 0; }
  double wrong_share() const { return visits ? double(wrong) / visits : 0; }
  double mean_turns() const { return visits ? turns_sum / visits : 0; }
  double mean_seconds() const { return right ? seconds_sum / right : 0; }
  double latency_percentile_ms(double p) const;
  void add(const VisitOutcome& v);
};

// Runs visits of each visitor to each destination index in `targets` with one recognizer
// and canceller (as one kiosk hears visitor after visitor). Errors name the synthesis or the
// destination that failed.
Result<TaskScore> run_visits(Recognizer& recognizer, audio::EchoCanceller& canceller,
                             std::span<const DestinationSpeech> destinations, std::span<const Visitor> visitors,
                             std::span<const std::int32_t> targets, const SimConfig& config,
                             std::vector<VisitOutcome>* outcomes = nullptr);

// The voices of the reports: `tuned` are those the recognizer's settings were chosen on
// (issue 9's tune split); `held` never were, four of them accents nobody tuned on.
std::vector<Visitor> tuned_visitors();
std::vector<Visitor> held_visitors();
std::vector<Visitor> reduced_held_visitors();  // the integration test's: two voices, one an accent

}  // namespace kiosk::speech::sim
