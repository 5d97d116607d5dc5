#include "recording.hpp"

#include <chrono>

#include "core/wav.hpp"
#include "hal/audio_alsa/mixdown.hpp"

namespace kiosk::speech {

namespace {

constexpr std::size_t kChunkSamples = 512;  // 32 ms at 16 kHz
constexpr std::int64_t kNsPerSample = 62'500;

}  // namespace

Result<std::vector<std::int16_t>> load_mono_16k(const std::string& path) {
  auto wav = read_wav(path);
  if (!wav) return wav.error();
  if (wav->sample_rate != 16000)
    return make_error(path + ": " + std::to_string(wav->sample_rate) +
                      " Hz; the recognizer takes 16000 Hz (sox IN.wav -r 16000 OUT.wav)");
  if (wav->channels == 1) return std::move(wav->samples);
  std::vector<std::int16_t> mono(wav->frames());
  hal::mix_mean(wav->samples, wav->channels, mono);
  return mono;
}

const RecognitionResult* Selection::reported() const {
  if (chosen >= 0) return &utterances[std::size_t(chosen)];
  return utterances.empty() ? nullptr : &utterances.back();
}

Selection run_recording(Recognizer& recognizer, std::span<const std::int16_t> samples) {
  Selection s;
  const auto t0 = std::chrono::steady_clock::now();
  const double cpu0 = recognizer.cpu_seconds();
  for (std::size_t at = 0; at < samples.size(); at += kChunkSamples) {
    const std::size_t n = std::min(kChunkSamples, samples.size() - at);
    recognizer.feed(samples.subspan(at, n), std::int64_t(at) * kNsPerSample, s.utterances);
  }
  if (auto last = recognizer.finish()) s.utterances.push_back(std::move(*last));
  s.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  s.decode_s = recognizer.cpu_seconds() - cpu0;
  s.audio_s = double(samples.size()) / 16000.0;
  for (std::size_t i = 0; i < s.utterances.size() && s.chosen < 0; ++i)
    if (s.utterances[i].destination >= 0) s.chosen = std::int32_t(i);
  return s;
}

}  // namespace kiosk::speech
