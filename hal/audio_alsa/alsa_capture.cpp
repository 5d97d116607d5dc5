#include "hal/audio_alsa/audio_alsa.hpp"

#include <alsa/asoundlib.h>

#include <algorithm>
#include <ctime>

#include "hal/audio_alsa/mixdown.hpp"

namespace kiosk::hal {

namespace {

constexpr int kMaxChannels = 8;

std::int64_t monotonic_ns() {
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);
  return std::int64_t(t.tv_sec) * 1'000'000'000 + t.tv_nsec;
}

Error alsa_error(const std::string& device, const char* call, int err) {
  return make_error(device + ": " + call + ": " + snd_strerror(err));
}

}  // namespace

struct AlsaCapture::Pcm {
  snd_pcm_t* handle = nullptr;
  ~Pcm() {
    if (handle) snd_pcm_close(handle);
  }
};

namespace {

// Format, channels, rate, period and buffer; fills `info`.
Status configure(snd_pcm_t* pcm, const AlsaCaptureOptions& o, AlsaCaptureInfo& info) {
  snd_pcm_hw_params_t* hw = nullptr;
  snd_pcm_hw_params_alloca(&hw);
  int err = snd_pcm_hw_params_any(pcm, hw);
  if (err < 0) return alsa_error(o.device, "snd_pcm_hw_params_any", err);
  if ((err = snd_pcm_hw_params_set_access(pcm, hw, SND_PCM_ACCESS_RW_INTERLEAVED)) < 0)
    return alsa_error(o.device, "snd_pcm_hw_params_set_access", err);
  info.s32 = snd_pcm_hw_params_set_format(pcm, hw, SND_PCM_FORMAT_S16_LE) < 0;
  if (info.s32 && (err = snd_pcm_hw_params_set_format(pcm, hw, SND_PCM_FORMAT_S32_LE)) < 0)
    return alsa_error(o.device, "snd_pcm_hw_params_set_format (S16_LE, S32_LE)", err);
  unsigned channels = unsigned(o.channels);
  if (channels == 0) snd_pcm_hw_params_get_channels_max(hw, &channels);
  channels = std::clamp(channels, 1u, unsigned(kMaxChannels));
  if ((err = snd_pcm_hw_params_set_channels_near(pcm, hw, &channels)) < 0)
    return alsa_error(o.device, "snd_pcm_hw_params_set_channels_near", err);
  if ((err = snd_pcm_hw_params_set_rate(pcm, hw, unsigned(kCaptureRateHz), 0)) < 0)
    return alsa_error(o.device, "snd_pcm_hw_params_set_rate (16000 Hz)", err);
  snd_pcm_uframes_t period = snd_pcm_uframes_t(o.period_frames), buffer = period * 8;
  snd_pcm_hw_params_set_period_size_near(pcm, hw, &period, nullptr);
  snd_pcm_hw_params_set_buffer_size_near(pcm, hw, &buffer);
  if ((err = snd_pcm_hw_params(pcm, hw)) < 0) return alsa_error(o.device, "snd_pcm_hw_params", err);
  info.channels = int(channels);
  return {};
}

}  // namespace

Result<std::unique_ptr<AlsaCapture>> AlsaCapture::open(const AlsaCaptureOptions& options) {
  std::unique_ptr<AlsaCapture> c(new AlsaCapture);
  c->options_ = options;
  c->pcm_ = std::make_unique<Pcm>();
  int err = snd_pcm_open(&c->pcm_->handle, options.device.c_str(), SND_PCM_STREAM_CAPTURE, SND_PCM_NONBLOCK);
  if (err < 0) return alsa_error(options.device, "snd_pcm_open (capture)", err);
  if (Status s = configure(c->pcm_->handle, options, c->info_); !s) return s.error();
  if ((err = snd_pcm_start(c->pcm_->handle)) < 0) return alsa_error(options.device, "snd_pcm_start", err);
  return c;
}

AlsaCapture::~AlsaCapture() = default;

Result<std::size_t> AlsaCapture::read(std::int64_t now_ns, std::int64_t deadline_ns, std::span<std::int16_t> out,
                                      std::int64_t* first_sample_ns) {
  snd_pcm_t* pcm = pcm_->handle;
  const int wait_ms = int(std::max<std::int64_t>(0, (deadline_ns - now_ns) / 1'000'000));
  snd_pcm_wait(pcm, wait_ms);
  const std::size_t ch = std::size_t(info_.channels);
  void* data = nullptr;
  if (info_.s32) frames32_.resize(out.size() * ch), data = frames32_.data();
  else frames16_.resize(out.size() * ch), data = frames16_.data();
  snd_pcm_sframes_t got = snd_pcm_readi(pcm, data, out.size());
  if (got == -EAGAIN) return std::size_t(0);
  if (got < 0) {
    ++overruns_;
    if (int err = snd_pcm_recover(pcm, int(got), 1); err < 0) return alsa_error(options_.device, "snd_pcm_readi", err);
    snd_pcm_start(pcm);
    return std::size_t(0);
  }
  snd_pcm_sframes_t queued = 0;
  if (snd_pcm_delay(pcm, &queued) < 0) queued = 0;
  const std::size_t n = std::size_t(got);
  if (first_sample_ns)
    *first_sample_ns = monotonic_ns() - (std::int64_t(queued) + std::int64_t(n)) * 1'000'000'000 / kCaptureRateHz;
  if (info_.s32) mix_mean(std::span<const std::int32_t>(frames32_.data(), n * ch), info_.channels, out.first(n));
  else mix_mean(std::span<const std::int16_t>(frames16_.data(), n * ch), info_.channels, out.first(n));
  return n;
}

}  // namespace kiosk::hal
