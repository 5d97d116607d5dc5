#include "voice/espeak_engine.hpp"

#include <espeak-ng/speak_lib.h>

#include <algorithm>
#include <cstring>
#include <mutex>
#include <string>

namespace kiosk::voice {
namespace {

// The engine's state: the library's globals are only touched with `mutex` held.
struct Engine {
  std::mutex mutex;
  int rate_hz = 0;       // 0 until initialised; < 0 when that failed
  EspeakParams applied;  // what espeak-ng is set to now
  bool any_applied = false;
  EspeakOutput* collecting = nullptr;  // the synthesis in progress
};

Engine& engine() {
  static Engine e;
  return e;
}

int collect(short* wav, int count, espeak_EVENT* event) {
  EspeakOutput* out = engine().collecting;
  if (out == nullptr) return 1;  // abort: nobody is listening
  if (wav != nullptr && count > 0) out->samples.insert(out->samples.end(), wav, wav + count);
  for (; event != nullptr && event->type != espeakEVENT_LIST_TERMINATED; ++event) {
    EspeakEvent e;
    e.audio_ms = event->audio_position;
    e.text_char = event->text_position;
    if (event->type == espeakEVENT_WORD) {
      e.kind = EspeakEvent::Kind::kWord;
      e.length_chars = event->length;
    } else if (event->type == espeakEVENT_PHONEME) {
      e.kind = EspeakEvent::Kind::kPhoneme;
      std::memcpy(e.phoneme, event->id.string, sizeof event->id.string);
    } else if (event->type == espeakEVENT_SENTENCE) {
      e.kind = EspeakEvent::Kind::kSentence;
    } else {
      continue;
    }
    out->events.push_back(e);
  }
  return 0;
}

// With the mutex held.
Status initialise(Engine& e) {
  if (e.rate_hz == 0) {
    e.rate_hz = espeak_Initialize(AUDIO_OUTPUT_SYNCHRONOUS, 0, nullptr,
                                  espeakINITIALIZE_PHONEME_EVENTS | espeakINITIALIZE_DONT_EXIT);
    if (e.rate_hz <= 0) e.rate_hz = -1;
    else espeak_SetSynthCallback(collect);
  }
  if (e.rate_hz < 0) return make_error("espeak-ng: cannot initialise (is espeak-ng-data installed?)");
  return {};
}

// With the mutex held.
Status apply(Engine& e, const EspeakParams& p) {
  if (e.any_applied && e.applied.voice == p.voice && e.applied.rate_wpm == p.rate_wpm && e.applied.pitch == p.pitch)
    return {};
  e.any_applied = false;
  if (espeak_SetVoiceByName(p.voice.c_str()) != EE_OK)
    return make_error("espeak-ng: no voice '" + p.voice + "' (espeak-ng --voices lists them)");
  if (espeak_SetParameter(espeakRATE, p.rate_wpm, 0) != EE_OK || espeak_SetParameter(espeakPITCH, p.pitch, 0) != EE_OK)
    return make_error("espeak-ng: cannot set rate " + std::to_string(p.rate_wpm) + " wpm, pitch " +
                      std::to_string(p.pitch));
  e.applied = p;
  e.any_applied = true;
  return {};
}

}  // namespace

Status check_params(const EspeakParams& p) {
  if (p.rate_wpm < espeakRATE_MINIMUM || p.rate_wpm > espeakRATE_MAXIMUM)
    return make_error("voice: rate " + std::to_string(p.rate_wpm) + " wpm is outside " +
                      std::to_string(espeakRATE_MINIMUM) + ".." + std::to_string(espeakRATE_MAXIMUM));
  if (p.pitch < 0 || p.pitch > 100) return make_error("voice: pitch " + std::to_string(p.pitch) + " is outside 0..100");
  Engine& e = engine();
  std::lock_guard lock(e.mutex);
  if (Status s = initialise(e); !s) return s;
  return apply(e, p);
}

Status espeak_synthesise(const EspeakParams& params, std::string_view utf8, EspeakOutput& out) {
  out.samples.clear();
  out.events.clear();
  Engine& e = engine();
  std::lock_guard lock(e.mutex);
  if (Status s = initialise(e); !s) return s;
  if (Status s = apply(e, params); !s) return s;
  const std::string text(utf8);  // espeak-ng wants it NUL-terminated
  e.collecting = &out;
  const espeak_ERROR r =
      espeak_Synth(text.c_str(), text.size() + 1, 0, POS_CHARACTER, 0, espeakCHARS_UTF8, nullptr, nullptr);
  e.collecting = nullptr;
  if (r != EE_OK) return make_error("espeak-ng: synthesis failed (error " + std::to_string(r) + ")");
  out.rate_hz = e.rate_hz;
  return {};
}

}  // namespace kiosk::voice
