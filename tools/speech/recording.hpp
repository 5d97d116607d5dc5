// Running the recognizer over a whole recording, as the box would hear it: the samples are fed
// in 32 ms chunks (the capture period), the stream is ended after the last one, and what the
// box would select is the first accepted utterance.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/result.hpp"
#include "speech/recognizer.hpp"

namespace kiosk::speech {

// A WAV file as 16 kHz mono: multichannel files are mixed down (mean of the channels, as the
// ALSA backend does). Other rates are refused, naming the file and its rate.
Result<std::vector<std::int16_t>> load_mono_16k(const std::string& path);

struct Selection {
  std::vector<RecognitionResult> utterances;
  std::int32_t chosen = -1;  // index into utterances of the first accepted one, or -1
  std::int32_t destination() const { return chosen < 0 ? -1 : utterances[std::size_t(chosen)].destination; }
  // The utterance reported: the chosen one, else the last one heard (nullptr: no speech at all).
  const RecognitionResult* reported() const;
  double decode_s = 0.0;  // CPU time the recognizer spent on this recording (feed + end of stream)
  double wall_s = 0.0;    // wall time of the same (higher on a loaded machine)
  double audio_s = 0.0;
  double rtf() const { return audio_s > 0.0 ? decode_s / audio_s : 0.0; }
};

Selection run_recording(Recognizer& recognizer, std::span<const std::int16_t> samples);

}  // namespace kiosk::speech
