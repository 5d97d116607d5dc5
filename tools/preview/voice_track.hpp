// The guide's voice on the preview's timeline. Each leg's English sentence is synthesised once,
// up front (runtime/voice: what the appliance does on a worker thread when a route is chosen),
// and placed where the leg starts being explained in a variant's ticks (the tick's `leg`
// changes while explaining), or where the previous sentence ends if that is later: sentences
// are never cut off or overlapped, and a leg traced faster than it is said is followed by the
// voice finishing it (the motion does not wait for the voice). Per tick the track gives the
// mouth openness and the subtitles: the English sentence revealed word by word as it is said
// (spoken_prefix), the Japanese one whole (shown, never spoken).
#pragma once

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "map/legs.hpp"
#include "route_playback.hpp"
#include "voice/voice_synth.hpp"

namespace kiosk::preview {

struct PlacedSentence {
  int leg = -1;
  double start_s = 0;      // on the playback's clock (tick / fps)
  double leg_start_s = 0;  // when the leg started being explained (start_s when the voice was free)
};

// What the voice does at one moment.
struct VoiceMoment {
  int leg = -1;              // the sentence shown (-1: none)
  float mouth_open = 0;      // 0..1
  std::string_view english;  // the spoken prefix of the leg's English sentence
  std::string_view japanese;
};

class VoiceTrack {
 public:
  // `set` has one utterance per leg and must outlive the track.
  VoiceTrack(const voice::UtteranceSet& set, std::span<const map::Leg> legs, const PlayedVariant& played, float fps);

  // `explaining`: the guide is still explaining (keeps the last sentence's subtitle up).
  VoiceMoment at(double t_s, bool explaining) const;
  // When the last sentence ends (0 when there is none).
  double end_s() const;
  // The voice as one mono track of duration_s at the utterances' rate, sentences mixed in.
  std::vector<std::int16_t> mix(double duration_s) const;
  int rate_hz() const;
  std::span<const PlacedSentence> sentences() const { return placed_; }

 private:
  const voice::UtteranceSet* set_;
  std::span<const map::Leg> legs_;
  std::vector<PlacedSentence> placed_;
};

}  // namespace kiosk::preview
