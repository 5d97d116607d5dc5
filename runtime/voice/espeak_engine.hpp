// The one espeak-ng in the process. The library keeps global state (the voice, the
// parameters, the callback) and is not thread-safe, so everything goes through here: it is
// initialised once, on first use, in synchronous mode (no audio device, no thread of its own:
// espeak_Synth returns when the whole sentence has been handed to the callback) with phoneme
// events, and every synthesis holds one process-wide mutex. Any thread may call it; calls run
// one at a time. Nothing else in the process may call espeak_* directly (a second
// espeak_Initialize would reset the state under a running synthesis).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/result.hpp"

namespace kiosk::voice {

struct EspeakParams {
  std::string voice = "en-us";  // an espeak-ng voice name (espeak-ng --voices)
  int rate_wpm = 160;           // words per minute, 80..450
  int pitch = 50;               // 0..100, 50 is the voice's normal pitch
};

// What espeak-ng reports, in its own terms.
struct EspeakEvent {
  enum class Kind : std::uint8_t { kWord, kPhoneme, kSentence };
  Kind kind = Kind::kWord;
  int audio_ms = 0;      // from the first sample of this synthesis
  int text_char = 0;     // 1-based character (not byte) position in the text
  int length_chars = 0;  // words only
  char phoneme[9] = {};  // phonemes only, e.g. "aI", "_:"
};

struct EspeakOutput {
  std::vector<std::int16_t> samples;
  int rate_hz = 0;
  std::vector<EspeakEvent> events;  // in the order espeak-ng sent them
};

// Checks the parameters' ranges and that the voice exists.
Status check_params(const EspeakParams& params);

// Synthesises UTF-8 text (no SSML) into `out`, overwriting it. Thread-safe (serialised).
// Fails when espeak-ng's data cannot be found, the voice does not exist or synthesis fails.
Status espeak_synthesise(const EspeakParams& params, std::string_view utf8, EspeakOutput& out);

}  // namespace kiosk::voice
