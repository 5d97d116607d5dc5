// SpeechWorker: the recognizer (runtime/speech) on its own thread, fed by a hal::AudioSource, handing what it
// heard to the tick thread through a lock-free SPSC queue. The tick thread only sets atomics
// (push-to-talk, presence) and polls plain events: it never blocks and never allocates here.
//
// Listening is on while the push-to-talk button is held (or a window the tick thread opened is
// running), or, when always-listening is enabled, while a visitor is present. Audio read while
// not listening is dropped. When listening turns off mid-utterance, the utterance ends there
// and is decided at once (releasing the button is the end of the request).
//
// Threads: start() spawns the worker; stop() (and the destructor) joins it. The recognizer and
// the source belong to the worker thread from start() to stop().
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <thread>
#include <vector>

#include "core/result.hpp"
#include "core/spsc_queue.hpp"
#include "hal/audio.hpp"
#include "hal/clock.hpp"
#include "speech/recognizer.hpp"

namespace kiosk::firmware {

using speech::RecognitionResult;
using speech::Recognizer;

// What the tick thread receives. Plain and fixed-size: copied through the queue.
struct SpeechEvent {
  enum class Kind : std::uint8_t {
    speech_started,  // the detector heard speech (overlay: "listening...")
    heard,           // one to three candidates (destination: the first): the visitor confirms or picks
    answered,        // an answer to the screen: answer (yes / no / pick, with pick)
    rejected,        // speech that selects nothing (overlay: "sorry?")
    audio_error,     // the source failed; text says why (the worker retries every 0.5 s)
  };
  Kind kind = Kind::rejected;
  std::int32_t destination = -1;  // index into map.destinations() for `heard`: the best candidate
  std::int32_t candidates[speech::kMaxCandidates] = {-1, -1, -1};  // best first
  std::int32_t candidate_count = 0;
  speech::AnswerKind answer = speech::AnswerKind::none;  // `answered`, or "no" before a new request
  std::int32_t pick = -1;                                // AnswerKind::pick: 0-based
  float confidence = 0.0f;                               // 0..1
  float playback_share = 0.0f;                           // of the utterance, the guide's voice playing
  std::uint32_t screen = 0;  // the tick's screen id when the speech began (set_listening_for_answer), 0: unknown
  std::int64_t speech_start_ns = 0;  // stream time
  std::int64_t decided_ns = 0;       // stream time of the sample that ended the utterance
  char text[96] = {};                // what was heard (truncated, NUL-terminated)
};

struct SpeechWorkerConfig {
  std::int64_t read_timeout_ns = 50'000'000;  // longest wait in AudioSource::read
  std::size_t read_samples = 512;             // 32 ms a read at most
};

class SpeechWorker {
 public:
  SpeechWorker(std::unique_ptr<Recognizer> recognizer, hal::AudioSource& source, const hal::Clock& clock,
               SpeechWorkerConfig config = {});
  ~SpeechWorker();
  SpeechWorker(const SpeechWorker&) = delete;
  SpeechWorker& operator=(const SpeechWorker&) = delete;

  Status start();
  void stop();

  // --- tick thread: lock-free, no allocation ---
  void set_push_to_talk(bool held) { push_to_talk_.store(held, std::memory_order_relaxed); }
  // Listen until stream time `until_ns` (a window opened by a button press); 0 closes it.
  void open_window_until(std::int64_t until_ns) { window_until_ns_.store(until_ns, std::memory_order_relaxed); }
  void set_always_listening(bool enabled) { always_listening_.store(enabled, std::memory_order_relaxed); }
  void set_presence(bool present) { presence_.store(present, std::memory_order_relaxed); }
  // Answers (yes / no / a number / "no, the library") while the screen asks for one, requests
  // otherwise; taken at the next utterance (speech::Recognizer::listen_for).
  // `screen` (GuideStateMachine::screen()) is latched when speech begins and carried by the
  // event, so an answer is taken only for the question it was said to.
  void set_listening_for_answer(bool answer, std::uint32_t screen = 0) {
    answer_.store(answer, std::memory_order_relaxed);
    screen_.store(screen, std::memory_order_relaxed);
  }
  std::optional<SpeechEvent> poll() { return events_.pop(); }
  // A hot swap of content: the worker adopts `next` (the new map's grammar) before its next
  // read and frees the old one on its own thread. Returns a replacement given earlier and not
  // adopted yet (the caller frees it off the tick). An atomic exchange.
  std::unique_ptr<Recognizer> replace_recognizer(std::unique_ptr<Recognizer> next) {
    return std::unique_ptr<Recognizer>(next_recognizer_.exchange(next.release(), std::memory_order_acq_rel));
  }
  bool listening() const { return listening_.load(std::memory_order_relaxed); }
  // Events lost because the tick thread did not poll for a long time.
  std::uint32_t dropped_events() const { return dropped_.load(std::memory_order_relaxed); }

 private:
  void run();
  bool wants_listening(std::int64_t now_ns) const;
  void handle(const RecognitionResult& r);
  void publish(const SpeechEvent& e);

  std::unique_ptr<Recognizer> recognizer_;
  std::atomic<Recognizer*> next_recognizer_{nullptr};  // replace_recognizer()'s, until adopted
  hal::AudioSource& source_;
  const hal::Clock& clock_;
  SpeechWorkerConfig config_;
  SpscQueue<SpeechEvent, 32> events_;
  std::atomic<bool> push_to_talk_{false}, always_listening_{false}, presence_{false}, listening_{false};
  std::atomic<bool> answer_{false};
  std::atomic<std::uint32_t> screen_{0};
  std::uint32_t utterance_screen_ = 0;  // worker thread: screen_ when the current speech began
  std::atomic<std::int64_t> window_until_ns_{0};
  std::atomic<bool> stop_{false};
  std::atomic<std::uint32_t> dropped_{0};
  std::thread thread_;
  std::vector<std::int16_t> buffer_;
  std::vector<RecognitionResult> results_;
};

// A RecognitionResult as the event the tick thread gets (heard, answered or rejected).
SpeechEvent to_event(const RecognitionResult& r);

}  // namespace kiosk::firmware
