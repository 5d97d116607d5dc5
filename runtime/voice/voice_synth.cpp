#include "voice/voice_synth.hpp"

#include <algorithm>
#include <chrono>
#include <cstring>

#include "voice/mouth_curve.hpp"
#include "voice/spoken_text.hpp"

namespace kiosk::voice {
namespace {

// Byte offset of each character of UTF-8 `s`, plus one for its end.
std::vector<std::uint32_t> char_starts(std::string_view s) {
  std::vector<std::uint32_t> starts;
  for (std::size_t i = 0; i < s.size(); ++i)
    if ((static_cast<unsigned char>(s[i]) & 0xC0) != 0x80) starts.push_back(static_cast<std::uint32_t>(i));
  starts.push_back(static_cast<std::uint32_t>(s.size()));
  return starts;
}

// The shown byte where spoken character `c` (1-based, as espeak-ng counts) begins.
std::uint32_t shown_byte(const SpokenText& spoken, const std::vector<std::uint32_t>& starts, int c) {
  const std::size_t k = std::clamp<std::size_t>(c > 0 ? std::size_t(c - 1) : 0, 0, starts.size() - 1);
  return spoken.shown_offset_bytes[starts[k]];
}

// Word events -> words in the shown text; a word ends at the first pause after it starts, or
// where the next one starts. espeak-ng may send a zero-length word at the end: dropped.
void words_of(const EspeakOutput& raw, const SpokenText& spoken, double duration_s, std::vector<WordTiming>& out) {
  const auto starts = char_starts(spoken.text);
  std::vector<double> pauses;
  for (const EspeakEvent& e : raw.events) {
    if (e.kind == EspeakEvent::Kind::kPhoneme && e.phoneme[0] == '_') pauses.push_back(e.audio_ms / 1000.0);
    if (e.kind != EspeakEvent::Kind::kWord || e.length_chars <= 0) continue;
    const std::uint32_t begin = shown_byte(spoken, starts, e.text_char);
    const std::uint32_t end = shown_byte(spoken, starts, e.text_char + e.length_chars);
    const double start_s = std::min(e.audio_ms / 1000.0, duration_s);
    if (!out.empty() && (start_s < out.back().start_s || begin < out.back().text_offset_bytes)) continue;
    out.push_back({start_s, duration_s, begin, std::max(begin, end) - begin});
  }
  for (std::size_t w = 0; w < out.size(); ++w) {
    if (w + 1 < out.size()) out[w].end_s = out[w + 1].start_s;
    const auto pause = std::upper_bound(pauses.begin(), pauses.end(), out[w].start_s);
    if (pause != pauses.end()) out[w].end_s = std::min(out[w].end_s, *pause);
  }
}

void mouth_of(const EspeakOutput& raw, Utterance& u) {
  std::vector<PhonemeStart> phonemes;
  for (const EspeakEvent& e : raw.events) {
    if (e.kind != EspeakEvent::Kind::kPhoneme) continue;
    PhonemeStart p;
    p.start_s = e.audio_ms / 1000.0;
    std::memcpy(p.name, e.phoneme, sizeof p.name);
    phonemes.push_back(p);
  }
  const bool voiced = std::any_of(phonemes.begin(), phonemes.end(),
                                  [](const PhonemeStart& p) { return phoneme_openness(p.name) > 0.0f; });
  u.mouth_source = voiced ? MouthSource::kPhonemes : MouthSource::kEnvelope;
  if (voiced) mouth_from_phonemes(phonemes, u.duration_s(), u.mouth);
  else mouth_from_envelope(u.samples, u.rate_hz, u.mouth);
}

}  // namespace

Result<VoiceSynth> VoiceSynth::create(const VoiceSettings& settings) {
  VoiceSynth synth(settings);
  if (Status s = check_params(synth.params()); !s) return s.error();
  return synth;
}

Result<Utterance> VoiceSynth::synthesise(std::string_view text) const {
  Utterance u;
  u.text = std::string(text);
  SpokenText spoken;
  make_spoken_text(text, spoken);
  EspeakOutput raw;
  if (Status s = espeak_synthesise(params(), spoken.text, raw); !s)
    return make_error(s.error().message + " (saying \"" + u.text + "\")");
  u.samples = std::move(raw.samples);
  u.rate_hz = raw.rate_hz;
  words_of(raw, spoken, u.duration_s(), u.words);
  mouth_of(raw, u);
  return u;
}

Result<UtteranceSet> VoiceSynth::synthesise_all(std::span<const std::string> texts) const {
  const auto t0 = std::chrono::steady_clock::now();
  UtteranceSet set;
  set.utterances.reserve(texts.size());
  for (const std::string& text : texts) {
    auto u = synthesise(text);
    if (!u) return u.error();
    set.utterances.push_back(std::move(*u));
  }
  set.synth_wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return set;
}

Result<UtteranceSet> VoiceSynth::synthesise_legs(std::span<const map::Leg> legs) const {
  std::vector<std::string> texts;
  texts.reserve(legs.size());
  for (const map::Leg& leg : legs) texts.push_back(leg.text_en);
  return synthesise_all(texts);
}

}  // namespace kiosk::voice
