// When the guide's own voice was playing, on the microphone's stream clock: the playback
// (the echo canceller's reference) noted 10 ms at a time, asked for the share of an
// utterance's span during which it was audible. A "yes" heard while the guide was saying
// "... please say yes or no" may be its own words leaking through the canceller, so an
// answer's playback share tells the state machine to trust it less (RecognitionResult).
// Allocates only at construction; a span older than the history counts as silent.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace kiosk::speech {

struct PlaybackActivityConfig {
  std::int32_t frame_samples = 160;    // 10 ms at 16 kHz
  std::int64_t frame_ns = 10'000'000;  // the stream time of one frame
  std::int32_t history_frames = 3000;  // 30 s: longer than any utterance
  double audible_rms = 200;            // a frame louder than this (16-bit) is the guide talking
};

class PlaybackActivity {
 public:
  explicit PlaybackActivity(PlaybackActivityConfig config = {});
  // The samples the speaker played, the first at stream time first_sample_ns (the same clock
  // as Recognizer::feed's). Any length; a partial last frame is judged on what it has.
  void note(std::span<const std::int16_t> reference, std::int64_t first_sample_ns);
  // Share (0..1) of [start_ns, end_ns) during which the playback was audible.
  float share(std::int64_t start_ns, std::int64_t end_ns) const;
  void clear();

 private:
  PlaybackActivityConfig config_;
  std::vector<std::int64_t> frame_of_slot_;  // which frame a slot holds (-1: none)
  std::vector<bool> audible_;
};

}  // namespace kiosk::speech
