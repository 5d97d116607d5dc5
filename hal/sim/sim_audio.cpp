#include "hal/sim/sim_audio.hpp"

#include <algorithm>
#include <cmath>

#include "core/random.hpp"
#include "core/wav.hpp"
#include "hal/sim/gaussian_table.hpp"

namespace kiosk::hal::sim {
namespace {

constexpr std::int64_t kNsPerSecond = 1'000'000'000;

// The sample nearest to t_ns on a clock of rate_hz that starts at 0 (no overflow for years).
std::int64_t nearest_sample(std::int64_t t_ns, int rate_hz) {
  if (t_ns <= 0) return 0;
  return t_ns / kNsPerSecond * rate_hz + (t_ns % kNsPerSecond * rate_hz + kNsPerSecond / 2) / kNsPerSecond;
}

std::int16_t saturate(float v) { return static_cast<std::int16_t>(std::lround(std::clamp(v, -32768.0f, 32767.0f))); }

Result<std::vector<std::int16_t>> read_clip(const AudioClip& clip) {
  auto wav = read_wav(clip.wav.string());
  if (!wav) return wav.error();
  if (wav->sample_rate != kCaptureRateHz || wav->channels != 1)
    return make_error(clip.wav.string() + ": " + std::to_string(wav->sample_rate) + " Hz, " +
                      std::to_string(wav->channels) + " channels: the sim microphone needs 16000 Hz mono");
  return std::move(wav->samples);
}

}  // namespace

Result<std::unique_ptr<SimAudioSource>> SimAudioSource::create(const Scenario& scenario) {
  auto source = std::make_unique<SimAudioSource>();
  for (const AudioClip& clip : scenario.audio) {
    auto samples = read_clip(clip);
    if (!samples) return samples.error();
    const auto first = static_cast<std::int64_t>(std::llround(clip.at_s * kCaptureRateHz));
    source->clips_.push_back({first, std::move(*samples)});
  }
  source->noise_rms_ = 32768.0f * std::pow(10.0f, scenario.noise_floor_dbfs / 20.0f);
  source->seed_ = scenario.seed;
  return source;
}

std::int16_t SimAudioSource::sample_at(std::int64_t n) const {
  std::uint64_t state = seed_ ^ (static_cast<std::uint64_t>(n) * 0x2545f4914f6cdd1dull);
  float v = noise_rms_ * standard_normal(splitmix64_next(state));
  for (const Clip& c : clips_) {
    const std::int64_t i = n - c.first_sample;
    if (i >= 0 && i < static_cast<std::int64_t>(c.samples.size())) v += c.samples[static_cast<std::size_t>(i)];
  }
  return saturate(v);
}

Result<std::size_t> SimAudioSource::read(std::int64_t now_ns, std::int64_t /*deadline_ns*/, std::span<std::int16_t> out,
                                         std::int64_t* first_sample_ns) {
  const std::int64_t end = nearest_sample(now_ns, kCaptureRateHz);  // samples before now_ns
  const auto n =
      static_cast<std::size_t>(std::clamp<std::int64_t>(end - next_sample_, 0, static_cast<std::int64_t>(out.size())));
  if (first_sample_ns) *first_sample_ns = next_sample_ * (kNsPerSecond / kCaptureRateHz);
  for (std::size_t i = 0; i < n; ++i) out[i] = sample_at(next_sample_ + static_cast<std::int64_t>(i));
  next_sample_ += static_cast<std::int64_t>(n);
  return n;
}

std::int64_t SimAudioSink::sample_index(std::int64_t t_ns) const { return nearest_sample(t_ns, rate_hz_); }

Status SimAudioSink::play(std::int64_t start_ns, std::span<const std::int16_t> samples) {
  const auto first = static_cast<std::size_t>(sample_index(start_ns));
  if (samples_.size() < first + samples.size()) samples_.resize(first + samples.size(), 0);
  for (std::size_t i = 0; i < samples.size(); ++i)
    samples_[first + i] = saturate(static_cast<float>(samples_[first + i]) + static_cast<float>(samples[i]));
  return {};
}

void SimAudioSink::stop(std::int64_t now_ns) {
  const auto cut = static_cast<std::size_t>(sample_index(now_ns));
  if (samples_.size() > cut) samples_.resize(cut);
}

Status SimAudioSink::save(const std::string& path) const { return write_wav_atomic(path, rate_hz_, 1, samples_); }

}  // namespace kiosk::hal::sim
