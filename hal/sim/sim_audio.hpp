// SimAudioSource: the sim microphone, the scenario's WAV clips placed at their at_s on a white
// noise floor (noise_floor_dbfs RMS), on a sample clock that starts at t = 0 (sample n is at
// n / 16 kHz). SimAudioSink: the guide's voice collected where it was played, saved as a WAV.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "hal/audio.hpp"
#include "hal/sim/scenario.hpp"

namespace kiosk::hal::sim {

class SimAudioSource final : public AudioSource {
 public:
  // Reads every clip; one that is not 16 kHz mono 16-bit PCM is an error naming the file.
  static Result<std::unique_ptr<SimAudioSource>> create(const Scenario& scenario);

  // The samples from the last call's end up to now_ns (at most out.size(); the rest come next
  // time). Never blocks: the deadline is ignored.
  Result<std::size_t> read(std::int64_t now_ns, std::int64_t deadline_ns, std::span<std::int16_t> out,
                           std::int64_t* first_sample_ns) override;

  // Sample n of the microphone signal (noise + clips), for tests.
  std::int16_t sample_at(std::int64_t n) const;

 private:
  struct Clip {
    std::int64_t first_sample = 0;
    std::vector<std::int16_t> samples;
  };
  std::vector<Clip> clips_;
  float noise_rms_ = 0;
  std::uint64_t seed_ = 1;
  std::int64_t next_sample_ = 0;
};

class SimAudioSink final : public AudioSink {
 public:
  explicit SimAudioSink(int rate_hz = kCaptureRateHz) : rate_hz_(rate_hz) {}

  int rate_hz() const override { return rate_hz_; }
  // Mixes the samples into the recording from start_ns on (overlaps add, saturating).
  Status play(std::int64_t start_ns, std::span<const std::int16_t> samples) override;
  // Room for `seconds` of recording, so that play() does not allocate within it (the loop).
  void reserve_seconds(double seconds) { samples_.reserve(static_cast<std::size_t>(seconds * rate_hz_)); }
  // Cuts everything after now_ns (what was playing and what was queued).
  void stop(std::int64_t now_ns) override;

  // The recording from t = 0 (silence where nothing played).
  std::span<const std::int16_t> samples() const { return samples_; }
  // Writes the recording as a mono WAV at rate_hz() (atomic replace).
  Status save(const std::string& path) const;

 private:
  std::int64_t sample_index(std::int64_t t_ns) const;

  int rate_hz_;
  std::vector<std::int16_t> samples_;
};

}  // namespace kiosk::hal::sim
