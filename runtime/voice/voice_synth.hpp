// VoiceSynth: shown sentences -> utterances (PCM, word timings, mouth curve), with espeak-ng.
// Synthesis is done ahead of time, never in a tick: a route's legs take a few ms each (see
// README.md), more than a tick can spare. VoiceSynth holds only its settings, so it is cheap to
// copy, and every method may be called from any thread (the engine serialises them): the
// appliance calls synthesise_legs on a worker thread when a route is chosen and hands the
// UtteranceSet (a plain value) to the loop.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/result.hpp"
#include "map/legs.hpp"
#include "voice/espeak_engine.hpp"
#include "voice/utterance.hpp"

namespace kiosk::voice {

struct VoiceSettings {
  std::string voice = "en-us";  // an espeak-ng voice name
  int rate_wpm = 160;           // words per minute, 80..450
  int pitch = 50;               // 0..100
};

// One utterance per sentence, in order (a route: one per leg, English text).
struct UtteranceSet {
  std::vector<Utterance> utterances;
  double synth_wall_s = 0;  // how long synthesising them took
};

class VoiceSynth {
 public:
  // Refuses settings out of range and a voice espeak-ng does not have; initialises the
  // process-wide engine on first use.
  static Result<VoiceSynth> create(const VoiceSettings& settings = {});

  // Says `text` (UTF-8, no markup). The utterance's text is `text` as given; word ranges point
  // into it. An empty text gives an empty utterance.
  Result<Utterance> synthesise(std::string_view text) const;
  Result<UtteranceSet> synthesise_all(std::span<const std::string> texts) const;
  // Each leg's English sentence (text_en); the Japanese one is only shown.
  Result<UtteranceSet> synthesise_legs(std::span<const map::Leg> legs) const;

  const VoiceSettings& settings() const { return settings_; }

 private:
  explicit VoiceSynth(const VoiceSettings& settings) : settings_(settings) {}
  EspeakParams params() const { return {settings_.voice, settings_.rate_wpm, settings_.pitch}; }

  VoiceSettings settings_;
};

}  // namespace kiosk::voice
