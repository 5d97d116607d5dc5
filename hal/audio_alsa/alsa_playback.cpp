#include <alsa/asoundlib.h>

#include <algorithm>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

#include "hal/audio_alsa/audio_alsa.hpp"

namespace kiosk::hal {

namespace {

constexpr std::size_t kWriteFrames = 1024;
// What may wait to be played: a minute of speech. Allocated once at open, so that play() on
// the tick thread copies into it and never allocates (a deque's blocks did, per sentence).
constexpr std::size_t kQueueSeconds = 60;

class AlsaPlayback : public AudioSink {
 public:
  AlsaPlayback(snd_pcm_t* pcm, int rate_hz)
      : pcm_(pcm),
        rate_hz_(rate_hz),
        ring_(kQueueSeconds * std::size_t(rate_hz)),
        chunk_(kWriteFrames),
        writer_([this] { run(); }) {}
  ~AlsaPlayback() override {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      quit_ = true;
    }
    wake_.notify_one();
    writer_.join();
    snd_pcm_close(pcm_);
  }
  int rate_hz() const override { return rate_hz_; }

  // start_ns is the loop's wish; a real device plays as soon as the queue reaches the samples.
  // Samples past the queue's minute are dropped (and said so).
  Status play(std::int64_t /*start_ns*/, std::span<const std::int16_t> samples) override {
    std::size_t kept = 0;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      kept = std::min(samples.size(), ring_.size() - queued_);
      for (std::size_t i = 0; i < kept; ++i) ring_[(head_ + queued_ + i) % ring_.size()] = samples[i];
      queued_ += kept;
    }
    wake_.notify_one();
    if (kept < samples.size())
      return make_error("ALSA playback: queue full, " + std::to_string(samples.size() - kept) + " samples dropped");
    return {};
  }

  void stop(std::int64_t /*now_ns*/) override {
    std::lock_guard<std::mutex> lock(mutex_);
    queued_ = 0;
    drop_ = true;
  }

 private:
  // Writer thread: takes up to kWriteFrames at a time and writes them (blocking in ALSA).
  void run() {
    for (;;) {
      std::size_t n = 0;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        wake_.wait(lock, [this] { return quit_ || drop_ || queued_ > 0; });
        if (quit_) return;
        if (drop_) {
          drop_ = false;
          snd_pcm_drop(pcm_);
          snd_pcm_prepare(pcm_);
          continue;
        }
        n = std::min(kWriteFrames, queued_);
        for (std::size_t i = 0; i < n; ++i) chunk_[i] = ring_[(head_ + i) % ring_.size()];
        head_ = (head_ + n) % ring_.size();
        queued_ -= n;
      }
      write(n);
    }
  }

  void write(std::size_t frames) {
    std::size_t done = 0;
    while (done < frames) {
      snd_pcm_sframes_t n = snd_pcm_writei(pcm_, chunk_.data() + done, frames - done);
      if (n < 0 && snd_pcm_recover(pcm_, int(n), 1) < 0) return;  // device gone: drop the chunk
      if (n > 0) done += std::size_t(n);
    }
  }

  snd_pcm_t* pcm_;
  int rate_hz_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::vector<std::int16_t> ring_;  // queued_ samples from head_ on, wrapping
  std::size_t head_ = 0, queued_ = 0;
  std::vector<std::int16_t> chunk_;  // the writer's copy, written outside the lock
  bool quit_ = false, drop_ = false;
  std::thread writer_;
};

}  // namespace

Result<std::unique_ptr<AudioSink>> open_alsa_playback(const AlsaPlaybackOptions& o) {
  snd_pcm_t* pcm = nullptr;
  int err = snd_pcm_open(&pcm, o.device.c_str(), SND_PCM_STREAM_PLAYBACK, 0);
  if (err < 0) return make_error(o.device + ": snd_pcm_open (playback): " + snd_strerror(err));
  // 16-bit mono, ALSA may resample (soft_resample 1), 100 ms of latency.
  err =
      snd_pcm_set_params(pcm, SND_PCM_FORMAT_S16_LE, SND_PCM_ACCESS_RW_INTERLEAVED, 1, unsigned(o.rate_hz), 1, 100000);
  if (err < 0) {
    snd_pcm_close(pcm);
    return make_error(o.device + ": snd_pcm_set_params (S16_LE mono " + std::to_string(o.rate_hz) +
                      " Hz): " + snd_strerror(err));
  }
  return std::unique_ptr<AudioSink>(new AlsaPlayback(pcm, o.rate_hz));
}

}  // namespace kiosk::hal
