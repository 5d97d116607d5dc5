// Speech for the appliance: the recogniser is made on a thread of its own after the first
// frame (pocketsphinx takes ~0.2 s to load the model and the map's grammar), then its worker
// (speech_worker.hpp) is started and published to the tick, which until then runs buttons only.
#pragma once

#include <atomic>
#include <memory>
#include <string>
#include <thread>

#include "firmware/workers/speech_worker.hpp"
#include "hal/audio.hpp"
#include "hal/clock.hpp"
#include "map/map_view.hpp"

namespace kiosk::firmware {

class SpeechService {
 public:
  SpeechService() = default;
  ~SpeechService() { stop(); }
  SpeechService(const SpeechService&) = delete;
  SpeechService& operator=(const SpeechService&) = delete;

  // Starts loading the recogniser for `map`'s destinations, fed by `microphone`.
  void start(const map::MapView& map, hal::AudioSource& microphone, const hal::Clock& clock);
  // The tick's side: the worker, or null until it is ready.
  SpeechWorker* worker() { return ready_.load(std::memory_order_acquire) ? worker_.get() : nullptr; }
  bool ready() const { return ready_.load(std::memory_order_acquire); }
  // The recogniser's thread has finished (ready, or failed): nothing uses the map given to start().
  bool settled() const { return settled_.load(std::memory_order_acquire); }
  // Why speech is off (the recogniser could not be made), empty otherwise. After stop().
  const std::string& error() const { return error_; }
  void stop();

 private:
  std::thread boot_;
  std::unique_ptr<SpeechWorker> worker_;
  std::atomic<bool> ready_{false};
  std::atomic<bool> settled_{false};
  std::string error_;
};

}  // namespace kiosk::firmware
