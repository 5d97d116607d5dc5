#include <alsa/asoundlib.h>

#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>

#include "audio_alsa.hpp"

namespace kiosk::hal {

namespace {

constexpr std::size_t kWriteFrames = 1024;

class AlsaPlayback : public AudioSink {
 public:
  AlsaPlayback(snd_pcm_t* pcm, int rate_hz) : pcm_(pcm), rate_hz_(rate_hz), writer_([this] { run(); }) {}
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
  Status play(std::int64_t /*start_ns*/, std::span<const std::int16_t> samples) override {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      queue_.insert(queue_.end(), samples.begin(), samples.end());
    }
    wake_.notify_one();
    return {};
  }

  void stop(std::int64_t /*now_ns*/) override {
    std::lock_guard<std::mutex> lock(mutex_);
    queue_.clear();
    drop_ = true;
  }

 private:
  // Writer thread: takes up to kWriteFrames at a time and writes them (blocking in ALSA).
  void run() {
    std::vector<std::int16_t> chunk;
    for (;;) {
      {
        std::unique_lock<std::mutex> lock(mutex_);
        wake_.wait(lock, [this] { return quit_ || drop_ || !queue_.empty(); });
        if (quit_) return;
        if (drop_) {
          drop_ = false;
          snd_pcm_drop(pcm_);
          snd_pcm_prepare(pcm_);
          continue;
        }
        const std::size_t n = std::min(kWriteFrames, queue_.size());
        chunk.assign(queue_.begin(), queue_.begin() + std::ptrdiff_t(n));
        queue_.erase(queue_.begin(), queue_.begin() + std::ptrdiff_t(n));
      }
      write(chunk);
    }
  }

  void write(const std::vector<std::int16_t>& chunk) {
    std::size_t done = 0;
    while (done < chunk.size()) {
      snd_pcm_sframes_t n = snd_pcm_writei(pcm_, chunk.data() + done, chunk.size() - done);
      if (n < 0 && snd_pcm_recover(pcm_, int(n), 1) < 0) return;  // device gone: drop the chunk
      if (n > 0) done += std::size_t(n);
    }
  }

  snd_pcm_t* pcm_;
  int rate_hz_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::int16_t> queue_;
  bool quit_ = false, drop_ = false;
  std::thread writer_;
};

}  // namespace

Result<std::unique_ptr<AudioSink>> open_alsa_playback(const AlsaPlaybackOptions& o) {
  snd_pcm_t* pcm = nullptr;
  int err = snd_pcm_open(&pcm, o.device.c_str(), SND_PCM_STREAM_PLAYBACK, 0);
  if (err < 0) return make_error(o.device + ": snd_pcm_open (playback): " + snd_strerror(err));
  // 16-bit mono, ALSA may resample (soft_resample 1), 100 ms of latency.
  err = snd_pcm_set_params(pcm, SND_PCM_FORMAT_S16_LE, SND_PCM_ACCESS_RW_INTERLEAVED, 1, unsigned(o.rate_hz), 1, 100000);
  if (err < 0) {
    snd_pcm_close(pcm);
    return make_error(o.device + ": snd_pcm_set_params (S16_LE mono " + std::to_string(o.rate_hz) + " Hz): " +
                      snd_strerror(err));
  }
  return std::unique_ptr<AudioSink>(new AlsaPlayback(pcm, o.rate_hz));
}

}  // namespace kiosk::hal
