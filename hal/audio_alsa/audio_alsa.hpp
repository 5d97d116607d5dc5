// ALSA backends of hal::AudioSource and hal::AudioSink.
//
// Capture opens a PCM by name ("hw:CARD=Sensor" for the Kinect v2 array, "default", "null"),
// at 16 kHz with the channel count asked for (0: the device's own, the most it offers up to 8),
// in S16_LE or else S32_LE (the Kinect's native format), and mixes every frame down to mono by
// the plain mean of the channels (mixdown.hpp says why not delay-and-sum yet). It runs
// non-blocking: read() waits with snd_pcm_wait until the deadline for at least one frame, and
// stamps the first sample from CLOCK_MONOTONIC minus the frames still queued (snd_pcm_delay).
// An overrun is recovered (snd_pcm_recover) and counted.
//
// Playback opens a PCM for 16-bit mono at rate_hz; play() queues the samples for a writer
// thread (a short mutex, no device call on the caller's thread); stop() drops what is queued
// and what the device still holds.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/result.hpp"
#include "hal/audio.hpp"

namespace kiosk::hal {

struct AlsaCaptureOptions {
  std::string device = "default";
  int channels = 0;         // 0: as many as the device offers (up to 8)
  int period_frames = 512;  // 32 ms at 16 kHz
};

struct AlsaCaptureInfo {
  int channels = 0;
  bool s32 = false;  // S32_LE frames (else S16_LE)
};

class AlsaCapture : public AudioSource {
 public:
  // Errors name the device and the ALSA call that failed with snd_strerror.
  static Result<std::unique_ptr<AlsaCapture>> open(const AlsaCaptureOptions& options);
  ~AlsaCapture() override;
  Result<std::size_t> read(std::int64_t now_ns, std::int64_t deadline_ns, std::span<std::int16_t> out,
                           std::int64_t* first_sample_ns) override;
  const AlsaCaptureInfo& info() const { return info_; }
  std::uint32_t overruns() const { return overruns_; }

 private:
  AlsaCapture() = default;
  struct Pcm;
  std::unique_ptr<Pcm> pcm_;
  AlsaCaptureOptions options_;
  AlsaCaptureInfo info_;
  std::vector<std::int16_t> frames16_;
  std::vector<std::int32_t> frames32_;
  std::uint32_t overruns_ = 0;
};

struct AlsaPlaybackOptions {
  std::string device = "default";
  int rate_hz = 22050;  // espeak-ng's rate
};

// Opens the playback device and starts its writer thread.
Result<std::unique_ptr<AudioSink>> open_alsa_playback(const AlsaPlaybackOptions& options);

}  // namespace kiosk::hal
