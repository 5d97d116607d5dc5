// The guide's voice during an explanation: every route's leg sentences are synthesised once,
// on a thread started at boot (espeak-ng; runtime/voice), so a tick only looks them up. When
// the guide starts on a leg, that leg's sentence is queued on the speaker: at once, or when the
// sentence before it ends (sentences are never cut or overlapped). Each tick gives the mouth's
// opening and the part of the sentence spoken so far (the subtitle) at that time.
// Until the voices are ready (a few hundred ms after boot) the guide explains silently.
#pragma once

#include <atomic>
#include <string_view>
#include <thread>
#include <vector>

#include "firmware/guide/content.hpp"
#include "hal/audio.hpp"
#include "planner/guide_player.hpp"
#include "voice/voice_synth.hpp"

namespace kiosk::firmware {

class GuideVoice {
 public:
  explicit GuideVoice(const Content& content);
  ~GuideVoice();
  GuideVoice(const GuideVoice&) = delete;
  GuideVoice& operator=(const GuideVoice&) = delete;

  // Starts synthesising every route's sentences on a worker thread.
  void start_synthesis(voice::VoiceSettings settings);
  bool ready() const { return ready_.load(std::memory_order_acquire); }
  // The synthesis thread has ended: ready, or failed (the guide explains silently).
  bool settled() const { return settled_.load(std::memory_order_acquire); }

  // A route begins: nothing of it has been said yet.
  void begin_route();
  // The route is dropped: what is still playing of it is cut.
  void stop(hal::AudioSink* sink, std::int64_t now_ns);
  // Queues the sentence of the leg the guide is on (of the route to `destination`), when new.
  void update(const planner::TickOutput& out, int destination, bool explaining, hal::AudioSink* sink,
              std::int64_t now_ns);

  float mouth_open(std::int64_t now_ns) const;
  // The sentence's leg (or -1) and its English text as far as it is spoken.
  int subtitle_leg() const { return sentence_leg_; }
  std::string_view subtitle(std::int64_t now_ns) const;
  std::size_t sentences_spoken() const { return sentences_spoken_; }

 private:
  const Content* content_;
  std::vector<voice::UtteranceSet> sets_;  // by destination; written by the worker before ready_
  std::atomic<bool> ready_{false};
  std::atomic<bool> settled_{false};
  std::thread worker_;
  const voice::Utterance* sentence_ = nullptr;  // being (or last) spoken, of the current route
  int queued_leg_ = -1;                         // the last leg whose sentence was queued
  int sentence_leg_ = -1;                       // the sentence being (or last) spoken
  std::int64_t sentence_start_ns_ = 0;
  std::int64_t voice_free_ns_ = 0;  // when the speaker is done with what is queued
  std::size_t sentences_spoken_ = 0;
};

}  // namespace kiosk::firmware
