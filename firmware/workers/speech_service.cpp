#include "firmware/workers/speech_service.hpp"

#include "speech/destination_speech.hpp"

namespace kiosk::firmware {

void SpeechService::start(const map::MapView& map, hal::AudioSource& microphone, const hal::Clock& clock) {
  boot_ = std::thread([this, &map, &microphone, &clock] {
    struct Settle {
      std::atomic<bool>& flag;
      ~Settle() { flag.store(true, std::memory_order_release); }
    } settle{settled_};
    auto recognizer = speech::Recognizer::create({}, speech::destination_speech(map));
    if (!recognizer) {
      error_ = recognizer.error().message;
      return;
    }
    worker_ = std::make_unique<SpeechWorker>(std::move(*recognizer), microphone, clock);
    if (Status s = worker_->start(); !s) {
      error_ = s.error().message;
      return;
    }
    ready_.store(true, std::memory_order_release);
  });
}

void SpeechService::stop() {
  if (boot_.joinable()) boot_.join();
  if (worker_) worker_->stop();
}

}  // namespace kiosk::firmware
